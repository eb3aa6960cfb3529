#include "PcgSolver.H"

#include "parallel/WaitPolicy.H"

#include "error/FatalError.H"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace sphdem
{

namespace
{

// Dot products are summed per block of rows, then over the blocks in order: the same bits
// whatever the number of threads (and from run to run), so that a run continued from a written
// time repeats the uninterrupted one on any machine.
constexpr long blockRows = 1024;

// Sweeps over the rows that sum up to three dot products: sums[k] = the sum over the rows of
// what `row(i, s)` adds to s[k], blockwise (see blockRows), threaded if `threads`.
class BlockSweep
{
public:
    BlockSweep(long n, std::vector<double>& partial, bool threads)
        : n_(n), blocks_((n + blockRows - 1) / blockRows), partial_(partial), threads_(threads)
    {
        partial_.resize(std::size_t(3 * blocks_));
    }

    template<class Row>
    std::array<double, 3> operator()(int nSums, Row&& row) const
    {
        std::array<double, 3> sums{0, 0, 0};
        const bool threads = threads_;
#pragma omp parallel for schedule(static) if (threads)
        for (long block = 0; block < blocks_; ++block)
        {
            std::array<double, 3> s{0, 0, 0};
            for (long i = block * blockRows; i < std::min(n_, (block + 1) * blockRows); ++i) row(i, s);
            for (int k = 0; k < nSums; ++k) partial_[std::size_t(3 * block + k)] = s[std::size_t(k)];
        }
        for (long block = 0; block < blocks_; ++block)
            for (int k = 0; k < nSums; ++k) sums[std::size_t(k)] += partial_[std::size_t(3 * block + k)];
        return sums;
    }

    long rows() const { return n_; }
    bool threaded() const { return threads_; }

private:
    long n_, blocks_;
    std::vector<double>& partial_;  // per block of rows: its share of each dot product
    bool threads_;
};

// The vectors of the iteration: the solver's workspace, x and b.
struct CgVectors
{
    double *r, *z, *p, *q, *invD, *x;
    const double* b;
};

// r = b - A x, z = D^-1 r, p = z (D the diagonal); returns b.b, r.r, r.z.
std::array<double, 3> startResiduals(const BlockSweep& sweep, const SparseMatrix& M, const CgVectors& v)
{
    return sweep(3, [&](long i, std::array<double, 3>& s) {
        double diagonal = 0;
        for (SparseMatrix::InnerIterator it(M, i); it; ++it)
            if (it.index() == i) diagonal += it.value();
        v.invD[i] = diagonal != 0 ? 1 / diagonal : 1;  // as Eigen's DiagonalPreconditioner
        v.r[i] = v.b[i] - rowTimes(M, i, v.x);
        v.z[i] = v.invD[i] * v.r[i];
        v.p[i] = v.z[i];
        s[0] += v.b[i] * v.b[i], s[1] += v.r[i] * v.r[i], s[2] += v.r[i] * v.z[i];
    });
}

// GAMG: z = M^-1 r, p = z if `first`; returns r.z.
double multigridPrecondition(AggregationAmg& amg, const BlockSweep& sweep, const CgVectors& v, bool first)
{
    amg.apply(v.r, v.z);
    return sweep(1, [&](long i, std::array<double, 3>& s) {
        if (first) v.p[i] = v.z[i];
        s[0] += v.r[i] * v.z[i];
    })[0];
}

// The iterations from the started r, z, p and r.z (`rz`) until r.r (`rr`, kept up to date) falls
// below stop2, with the diagonal preconditioner or `amg`. Counted as Eigen's ConjugateGradient
// counts them: the iteration that converges is not.
long iterate(const SparseMatrix& M, const BlockSweep& sweep, const CgVectors& v, AggregationAmg* amg, long maxIter,
             double stop2, double& rr, double rz)
{
    const long n = sweep.rows();
    const bool threads = sweep.threaded();
    long iterations = 0;
    while (rr >= stop2 && iterations < maxIter && rz != 0)
    {
        const double pq = sweep(1, [&](long i, std::array<double, 3>& s) {
            v.q[i] = rowTimes(M, i, v.p);
            s[0] += v.p[i] * v.q[i];
        })[0];
        const double alpha = rz / pq;
        const bool diagonal = !amg;  // (GAMG's z and r.z come after this sweep)
        const auto updated = sweep(2, [&](long i, std::array<double, 3>& s) {
            v.x[i] += alpha * v.p[i];
            v.r[i] -= alpha * v.q[i];
            if (diagonal)
            {
                v.z[i] = v.invD[i] * v.r[i];
                s[0] += v.r[i] * v.z[i];
            }
            s[1] += v.r[i] * v.r[i];
        });
        rr = updated[1];
        if (rr < stop2) break;
        ++iterations;
        const double rzNew = amg ? multigridPrecondition(*amg, sweep, v, false) : updated[0];
        const double beta = rzNew / rz;
        rz = rzNew;
#pragma omp parallel for schedule(static) if (threads)
        for (long i = 0; i < n; ++i) v.p[i] = v.z[i] + beta * v.p[i];
    }
    return iterations;
}

// |b - A x|^2, the true residual (the recursion drifts from it in round-off).
double squaredResidual(const BlockSweep& sweep, const SparseMatrix& M, const CgVectors& v)
{
    return sweep(1, [&](long i, std::array<double, 3>& s) {
        const double e = v.b[i] - rowTimes(M, i, v.x);
        s[0] += e * e;
    })[0];
}

}  // namespace

PcgSolver::PcgSolver(const Dictionary& dict, Preconditioner preconditioner)
    : amg_(preconditioner == Preconditioner::GAMG ? std::make_unique<AggregationAmg>() : nullptr)
{
    readControls(dict);
    if (amg_) rebuildFactor_ = dict.getCheckedOrDefault<double>("rebuildFactor", 1.5, [](double f) { return f >= 1; }, "a factor >= 1");
}

void PcgSolver::renumberRows(const std::vector<long>& previousRow)
{
    if (!amg_) return;
    amg_->renumber(previousRow);
    if (amg_->rows() == 0) return;  // dropped: a row is new
    std::vector<long> buildRowOf(previousRow.size());
    for (std::size_t r = 0; r < previousRow.size(); ++r) buildRowOf[r] = buildRowOf_[std::size_t(previousRow[r])];
    buildRowOf_.swap(buildRowOf);
}

bool PcgSolver::readyHierarchy(const SparseMatrix& M)
{
    const bool keep = !rebuild_ && amg_->rows() == M.rows();
    if (keep) amg_->refresh(M);
    else
    {
        buildMatrix_ = M;
        buildRowOf_.resize(std::size_t(M.rows()));
        std::iota(buildRowOf_.begin(), buildRowOf_.end(), 0L);
        amg_->build(buildMatrix_);
        ++builds_;
    }
    rebuild_ = false;
    return keep;
}

void PcgSolver::writeState(Dictionary& state) const
{
    if (!amg_ || amg_->rows() == 0) return;
    Dictionary& g = state.addDict("GAMG");
    const SparseMatrix& A = buildMatrix_;
    g.set("buildRows", label(A.rows()));
    g.set("buildRowStarts", std::vector<int>(A.outerIndexPtr(), A.outerIndexPtr() + A.rows() + 1));
    g.set("buildColumns", std::vector<int>(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros()));
    g.set("buildValues", std::vector<double>(A.valuePtr(), A.valuePtr() + A.nonZeros()));
    g.set("buildRowOf", buildRowOf_);
    g.set("iterationsAfterBuild", label(iterationsAfterBuild_));
    g.set("rebuild", rebuild_);
}

void PcgSolver::readState(const Dictionary& state, const std::string& file)
{
    if (!amg_ || !state.found("GAMG")) return;
    const Dictionary& g = state.subDict("GAMG");
    const label n = g.get<label>("buildRows");
    const auto starts = g.get<std::vector<int>>("buildRowStarts"), columns = g.get<std::vector<int>>("buildColumns");
    const auto values = g.get<std::vector<double>>("buildValues");
    buildRowOf_ = g.get<std::vector<long>>("buildRowOf");
    const bool consistent = n >= 0 && starts.size() == std::size_t(n + 1) && buildRowOf_.size() == std::size_t(n) && starts.front() == 0
                            && std::is_sorted(starts.begin(), starts.end()) && std::size_t(starts.back()) == columns.size()
                            && columns.size() == values.size()
                            && std::all_of(columns.begin(), columns.end(), [n](int c) { return c >= 0 && c < n; })
                            && std::all_of(buildRowOf_.begin(), buildRowOf_.end(), [n](long r) { return r >= 0 && r < n; });
    if (!consistent)
        throw FatalError(file, 0, "entry 'GAMG': the kept hierarchy's matrix and rows do not fit together (a damaged file); "
                                  "delete the file to build the hierarchy anew");
    buildMatrix_.resize(n, n);
    buildMatrix_.resizeNonZeros(long(columns.size()));
    std::copy(starts.begin(), starts.end(), buildMatrix_.outerIndexPtr());
    std::copy(columns.begin(), columns.end(), buildMatrix_.innerIndexPtr());
    std::copy(values.begin(), values.end(), buildMatrix_.valuePtr());
    amg_->build(buildMatrix_);
    amg_->renumber(buildRowOf_);
    iterationsAfterBuild_ = g.get<label>("iterationsAfterBuild");
    rebuild_ = g.get<bool>("rebuild");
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
    const CgVectors v{r_.data(), z_.data(), p_.data(), q_.data(), inverseDiagonal_.data(), x.data(), b.data()};
    // Three parallel loops per iteration: with sleeping threads they pay from about this size.
    const BlockSweep sweep(n, partial_, worthThreading(std::size_t(n)));

    const auto start = startResiduals(sweep, M, v);
    const double bb = start[0];
    double rr = start[1], rz = start[2];
    const double bNorm = std::sqrt(bb);
    perf.initialResidual = bNorm > 0 ? std::sqrt(rr) / bNorm : std::sqrt(rr);
    const double target = std::max(tolerance_, relTol_ * perf.initialResidual);
    const double stop2 = target * target * (bNorm > 0 ? bb : 1.0);
    const bool multigrid = amg_ && rr >= stop2;  // (a guess that has converged needs no hierarchy)
    const bool kept = multigrid && readyHierarchy(M);
    if (multigrid) rz = multigridPrecondition(*amg_, sweep, v, true);
    perf.iterations = iterate(M, sweep, v, amg_.get(), maxIter_, stop2, rr, rz);
    if (kept && rr >= stop2)  // the kept hierarchy failed: a fresh one goes on from here
    {
        rebuild_ = true;
        readyHierarchy(M);
        rz = multigridPrecondition(*amg_, sweep, v, true);
        iterationsAfterBuild_ = iterate(M, sweep, v, amg_.get(), maxIter_, stop2, rr, rz);  // the new build's
        perf.iterations += iterationsAfterBuild_;
    }
    else if (kept) rebuild_ = double(perf.iterations) > rebuildFactor_ * double(iterationsAfterBuild_) + 1;
    else if (multigrid) iterationsAfterBuild_ = perf.iterations;
    // The true residual, as the other solvers report.
    const double trueRr = squaredResidual(sweep, M, v);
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
