#include "PcgSolver.H"

#include "parallel/WaitPolicy.H"

#include <algorithm>
#include <array>
#include <cmath>

namespace sphdem
{

namespace
{

// Dot products are summed per block of rows, then over the blocks in order: the same bits
// whatever the number of threads (and from run to run), so that a run continued from a written
// time repeats the uninterrupted one on any machine.
constexpr long blockRows = 1024;

}  // namespace

PcgSolver::PcgSolver(const Dictionary& dict, Preconditioner preconditioner)
    : amg_(preconditioner == Preconditioner::GAMG ? std::make_unique<AggregationAmg>() : nullptr)
{
    readControls(dict);
}

SolverPerformance PcgSolver::solve(const SparseMatrix& A, const VectorX& b, VectorX& x)
{
    SolverPerformance perf;
    perf.solverName = amg_ ? "PCG(GAMG)" : "PCG";
    const long n = A.rows();
    if (x.size() != n) x = VectorX::Zero(n);
    const SparseMatrix* compressed = &A;
    SparseMatrix copy;
    if (!A.isCompressed()) copy = A, copy.makeCompressed(), compressed = &copy;
    const SparseMatrix& M = *compressed;
    for (auto* v : {&r_, &z_, &p_, &q_, &inverseDiagonal_}) v->resize(std::size_t(n));
    double *r = r_.data(), *z = z_.data(), *p = p_.data(), *q = q_.data(), *invD = inverseDiagonal_.data(), *xv = x.data();
    const double* bv = b.data();
    const long blocks = (n + blockRows - 1) / blockRows;
    partial_.resize(std::size_t(3 * blocks));
    // Three parallel loops per iteration: with sleeping threads they pay from about this size.
    const bool threads = worthThreading(std::size_t(n));
    // sums[k] = the sum over the rows of what `row(i, s)` adds to s[k], blockwise (see blockRows).
    const auto sweep = [&](int nSums, auto&& row) {
        std::array<double, 3> sums{0, 0, 0};
#pragma omp parallel for schedule(static) if (threads)
        for (long block = 0; block < blocks; ++block)
        {
            std::array<double, 3> s{0, 0, 0};
            for (long i = block * blockRows; i < std::min(n, (block + 1) * blockRows); ++i) row(i, s);
            for (int k = 0; k < nSums; ++k) partial_[std::size_t(3 * block + k)] = s[std::size_t(k)];
        }
        for (long block = 0; block < blocks; ++block)
            for (int k = 0; k < nSums; ++k) sums[std::size_t(k)] += partial_[std::size_t(3 * block + k)];
        return sums;
    };

    // GAMG: z = M^-1 r, p = z if `first`; returns r.z.
    const auto precondition = [&](bool first) {
        amg_->apply(r, z);
        return sweep(1, [&](long i, std::array<double, 3>& s) {
            if (first) p[i] = z[i];
            s[0] += r[i] * z[i];
        })[0];
    };
    const auto start = sweep(3, [&](long i, std::array<double, 3>& s) {
        double diagonal = 0;
        for (SparseMatrix::InnerIterator it(M, i); it; ++it)
            if (it.index() == i) diagonal += it.value();
        invD[i] = diagonal != 0 ? 1 / diagonal : 1;  // as Eigen's DiagonalPreconditioner
        r[i] = bv[i] - rowTimes(M, i, xv);
        z[i] = invD[i] * r[i];
        p[i] = z[i];
        s[0] += bv[i] * bv[i], s[1] += r[i] * r[i], s[2] += r[i] * z[i];
    });
    const double bb = start[0];
    double rr = start[1], rz = start[2];
    const double bNorm = std::sqrt(bb);
    perf.initialResidual = bNorm > 0 ? std::sqrt(rr) / bNorm : std::sqrt(rr);
    const double target = std::max(tolerance_, relTol_ * perf.initialResidual);
    const double stop2 = target * target * (bNorm > 0 ? bb : 1.0);
    if (amg_ && rr >= stop2)  // (a guess that has converged needs no hierarchy)
    {
        amg_->build(*compressed);
        rz = precondition(true);
    }
    // Counted as Eigen's ConjugateGradient counts them: the iteration that converges is not.
    long iterations = 0;
    while (rr >= stop2 && iterations < maxIter_ && rz != 0)
    {
        const double pq = sweep(1, [&](long i, std::array<double, 3>& s) {
            q[i] = rowTimes(M, i, p);
            s[0] += p[i] * q[i];
        })[0];
        const double alpha = rz / pq;
        const bool diagonal = !amg_;  // (GAMG's z and r.z come after this sweep)
        const auto updated = sweep(2, [&](long i, std::array<double, 3>& s) {
            xv[i] += alpha * p[i];
            r[i] -= alpha * q[i];
            if (diagonal)
            {
                z[i] = invD[i] * r[i];
                s[0] += r[i] * z[i];
            }
            s[1] += r[i] * r[i];
        });
        rr = updated[1];
        if (rr < stop2) break;
        ++iterations;
        const double rzNew = amg_ ? precondition(false) : updated[0];
        const double beta = rzNew / rz;
        rz = rzNew;
#pragma omp parallel for schedule(static) if (threads)
        for (long i = 0; i < n; ++i) p[i] = z[i] + beta * p[i];
    }
    // The true residual (the recursion drifts from it in round-off), as the other solvers report.
    const double trueRr = sweep(1, [&](long i, std::array<double, 3>& s) {
        const double e = bv[i] - rowTimes(M, i, xv);
        s[0] += e * e;
    })[0];
    perf.iterations = iterations;
    perf.finalResidual = bNorm > 0 ? std::sqrt(trueRr) / bNorm : std::sqrt(trueRr);
    perf.converged = rr < stop2 && x.allFinite();  // the recursion's test, as Eigen's CG
    return perf;
}

}  // namespace sphdem

// PCG's preconditioners diagonal and GAMG (their rank: the place in PressureSolver.H's list).
addToRunTimeSelectionTable(sphdem::PressureSolver::PcgPreconditioners, "diagonal", [](const sphdem::Dictionary& d) {
    return std::make_unique<sphdem::PcgSolver>(d, sphdem::PcgSolver::Preconditioner::diagonal);
}, 1)
addToRunTimeSelectionTable(sphdem::PressureSolver::PcgPreconditioners, "GAMG", [](const sphdem::Dictionary& d) {
    return std::make_unique<sphdem::PcgSolver>(d, sphdem::PcgSolver::Preconditioner::GAMG);
}, 3)
