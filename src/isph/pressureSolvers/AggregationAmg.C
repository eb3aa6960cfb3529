#include "AggregationAmg.H"

#include "error/FatalError.H"
#include "parallel/WaitPolicy.H"

#include <algorithm>
#include <cmath>

#include <omp.h>

namespace sphdem
{

namespace
{

constexpr double strongThreshold = 0.5;
constexpr long coarseSize = 300;          // rows solved directly
constexpr std::size_t maxLevels = 20;
// The smoother's damping times rho(D^-1 A): Chebyshev's degree-1 polynomial over [rho / 4, rho]
// (on the gate collapse's matrix 14-16 iterations against 11-18 for degree 2 with interval
// ratios 4 to 30, at two thirds of the cost per iteration).
constexpr double jacobiDamping = 1.6;

// Loops over a level's rows run threaded where they pay (with sleeping threads each loop wakes
// them by a system call).
bool threaded(long n) { return worthThreading(std::size_t(n)); }

std::vector<double> diagonalOf(const SparseMatrix& A)
{
    std::vector<double> d(std::size_t(A.rows()), 0.0);
#pragma omp parallel for schedule(static) if (threaded(A.rows()))
    for (long i = 0; i < A.rows(); ++i)
        for (SparseMatrix::InnerIterator it(A, i); it; ++it)
            if (it.index() == i) d[std::size_t(i)] += it.value();
    return d;
}

// j is a strong neighbour of i if |a_ij| >= theta max_k |a_ik| (theta = 0.5): relative to the
// row's largest coupling, so that the kernel's nearest neighbours are strong whatever the stencil's
// width (20 neighbours in 2D, 75 in 3D). The usual a_ij^2 > theta^2 a_ii a_jj (theta 0.08, as
// AMGCL's) left most 3D rows with no strong neighbour: 73 iterations against 14 on a 19 000-row
// still water block, and 16 against 16 on the 2D gate collapse. bound_i = theta max_k |a_ik|.
std::vector<double> strongBounds(const SparseMatrix& A)
{
    std::vector<double> bound(std::size_t(A.rows()), 0.0);
#pragma omp parallel for schedule(static) if (threaded(A.rows()))
    for (long i = 0; i < A.rows(); ++i)
        for (SparseMatrix::InnerIterator it(A, i); it; ++it)
            if (it.index() != i) bound[std::size_t(i)] = std::max(bound[std::size_t(i)], strongThreshold * std::abs(it.value()));
    return bound;
}

bool isStrong(const SparseMatrix::InnerIterator& it, long i, const std::vector<double>& bound)
{
    return it.index() != i && it.value() != 0 && std::abs(it.value()) >= bound[std::size_t(i)];
}

// A matrix built row by row on all threads: row(i, column, value) appends row i's entries to its
// thread's arrays; the rows are then laid out in order, so the matrix does not depend on the
// number of threads. Rows may come unsorted (Eigen's products over them do not mind; its
// conversions and solvers want them sorted).
struct alignas(64) RowBuffer  // one cache line apart: threads appending side by side share none
{
    std::vector<int> column;
    std::vector<double> value;
};

template<class Row>
SparseMatrix buildRows(long rows, long cols, Row&& row)
{
    SparseMatrix M(rows, cols);
    int* outer = M.outerIndexPtr();
    outer[0] = 0;
    const int maxThreads = threaded(rows) ? omp_get_max_threads() : 1;
    std::vector<RowBuffer> buffers(static_cast<std::size_t>(maxThreads));
    std::vector<long> firstRow(std::size_t(maxThreads), rows);
#pragma omp parallel num_threads(maxThreads)
    {
        const long t = omp_get_thread_num(), nt = omp_get_num_threads();
        const long lo = rows * t / nt, hi = rows * (t + 1) / nt;
        firstRow[std::size_t(t)] = lo;
        RowBuffer& b = buffers[std::size_t(t)];
        for (long i = lo; i < hi; ++i)
        {
            const std::size_t before = b.column.size();
            row(i, b.column, b.value);
            outer[i + 1] = int(b.column.size() - before);
        }
    }
    for (long i = 0; i < rows; ++i) outer[i + 1] += outer[i];
    M.resizeNonZeros(outer[rows]);
    for (std::size_t t = 0; t < buffers.size(); ++t)
        if (firstRow[t] < rows)
        {
            std::copy(buffers[t].column.begin(), buffers[t].column.end(), M.innerIndexPtr() + outer[firstRow[t]]);
            std::copy(buffers[t].value.begin(), buffers[t].value.end(), M.valuePtr() + outer[firstRow[t]]);
        }
    return M;
}

// The aggregate of each row (-1: no strong neighbour, left to the smoother); returns their number.
long aggregate(const SparseMatrix& A, const std::vector<double>& bound, std::vector<long>& agg)
{
    const long n = A.rows();
    agg.assign(std::size_t(n), -1);
    long count = 0;
    // 1. Seeds: a row whose strong neighbours are all free takes them.
    for (long i = 0; i < n; ++i)
    {
        if (agg[std::size_t(i)] >= 0) continue;
        bool free = true, any = false;
        for (SparseMatrix::InnerIterator it(A, i); it && free; ++it)
            if (isStrong(it, i, bound)) any = true, free = agg[std::size_t(it.index())] < 0;
        if (!any || !free) continue;
        agg[std::size_t(i)] = count;
        for (SparseMatrix::InnerIterator it(A, i); it; ++it)
            if (isStrong(it, i, bound)) agg[std::size_t(it.index())] = count;
        ++count;
    }
    // 2. The rest join the aggregate of their strongest aggregated neighbour (from step 1), or
    // 3. seed one with their free strong neighbours.
    const std::vector<long> seeded = agg;
    for (long i = 0; i < n; ++i)
    {
        if (agg[std::size_t(i)] >= 0) continue;
        double strongest = 0;
        bool any = false;
        for (SparseMatrix::InnerIterator it(A, i); it; ++it)
            if (isStrong(it, i, bound))
            {
                any = true;
                if (seeded[std::size_t(it.index())] >= 0 && std::abs(it.value()) > strongest)
                {
                    strongest = std::abs(it.value());
                    agg[std::size_t(i)] = seeded[std::size_t(it.index())];
                }
            }
        if (!any || agg[std::size_t(i)] >= 0) continue;
        agg[std::size_t(i)] = count;
        for (SparseMatrix::InnerIterator it(A, i); it; ++it)
            if (isStrong(it, i, bound) && agg[std::size_t(it.index())] < 0) agg[std::size_t(it.index())] = count;
        ++count;
    }
    return count;
}

// A row's columns into ascending order: an insertion sort of the row begun at `first` (a
// prolongator's row: a handful of entries).
void sortRow(std::vector<int>& column, std::vector<double>& value, std::size_t first)
{
    for (std::size_t k = first + 1; k < column.size(); ++k)
        for (std::size_t m = k; m > first && column[m - 1] > column[m]; --m)
        {
            std::swap(column[m - 1], column[m]);
            std::swap(value[m - 1], value[m]);
        }
}

// P = (I - w D_F^-1 A_F) P_tent, row by row: row i is (1 - w) on its own aggregate and
// -w a_ij / dF_i on each strong neighbour j's (dF: the diagonal with the weak entries lumped in).
SparseMatrix smoothedProlongator(const SparseMatrix& A, const std::vector<double>& d, const std::vector<double>& bound,
                                 const std::vector<long>& agg, long nCoarse)
{
    const long n = A.rows();
    std::vector<double> dF(static_cast<std::size_t>(n));
    double rho = 0;  // Gershgorin's bound of rho(D_F^-1 A_F)
#pragma omp parallel for schedule(static) reduction(max : rho) if (threaded(n))
    for (long i = 0; i < n; ++i)
    {
        double lumped = 0, strong = 0;
        for (SparseMatrix::InnerIterator it(A, i); it; ++it)
            if (isStrong(it, i, bound)) strong += std::abs(it.value());
            else if (it.index() != i) lumped += it.value();
        dF[std::size_t(i)] = d[std::size_t(i)] + lumped;
        if (dF[std::size_t(i)] > 0) rho = std::max(rho, 1 + strong / dF[std::size_t(i)]);
    }
    const double w = rho > 0 ? 4 / (3 * rho) : 0;
    return buildRows(n, nCoarse, [&](long i, std::vector<int>& column, std::vector<double>& value) {
        const std::size_t first = column.size();
        const auto add = [&](int c, double v) {  // into row i's entries (a handful: no search structure)
            for (std::size_t k = first; k < column.size(); ++k)
                if (column[k] == c) return void(value[k] += v);
            column.push_back(c);
            value.push_back(v);
        };
        const double di = dF[std::size_t(i)];
        if (agg[std::size_t(i)] >= 0) add(int(agg[std::size_t(i)]), 1 - w);
        if (di > 0)
            for (SparseMatrix::InnerIterator it(A, i); it; ++it)
                if (isStrong(it, i, bound) && agg[std::size_t(it.index())] >= 0)
                    add(int(agg[std::size_t(it.index())]), -w * it.value() / di);
        sortRow(column, value, first);
    });
}

// X Y by Gustavson's row-by-row product, on all threads; each row's columns ascending if `sorted`.
SparseMatrix multiply(const SparseMatrix& X, const SparseMatrix& Y, bool sorted)
{
    // Per thread, by column of Y: the row being summed there (-1: none yet) and its sum.
    struct Accumulator
    {
        std::vector<long> row;
        std::vector<double> sum;
    };
    std::vector<Accumulator> accumulators(static_cast<std::size_t>(omp_get_max_threads()));
    return buildRows(X.rows(), Y.cols(), [&](long i, std::vector<int>& column, std::vector<double>& value) {
        Accumulator& a = accumulators[std::size_t(omp_get_thread_num())];
        if (a.row.empty()) a.row.assign(std::size_t(Y.cols()), -1), a.sum.resize(std::size_t(Y.cols()));
        const std::size_t first = column.size();
        for (SparseMatrix::InnerIterator x(X, i); x; ++x)
            for (SparseMatrix::InnerIterator y(Y, x.index()); y; ++y)
            {
                const std::size_t c = std::size_t(y.index());
                if (a.row[c] != i)
                {
                    a.row[c] = i;
                    a.sum[c] = 0;
                    column.push_back(int(c));
                }
                a.sum[c] += x.value() * y.value();
            }
        if (sorted) std::sort(column.begin() + long(first), column.end());
        for (std::size_t k = first; k < column.size(); ++k) value.push_back(a.sum[std::size_t(column[k])]);
    });
}

// Gershgorin's bound of rho(D^-1 A).
double spectralBound(const SparseMatrix& A, const std::vector<double>& invD)
{
    double rho = 0;
#pragma omp parallel for schedule(static) reduction(max : rho) if (threaded(A.rows()))
    for (long i = 0; i < A.rows(); ++i)
    {
        double s = 0;
        for (SparseMatrix::InnerIterator it(A, i); it; ++it) s += std::abs(it.value());
        rho = std::max(rho, s * std::abs(invD[std::size_t(i)]));
    }
    return rho;
}

}  // namespace

void AggregationAmg::build(const SparseMatrix& A)
{
    levels_.clear();
    levels_.reserve(maxLevels);
    levels_.emplace_back();
    levels_.back().A = &A;
    while (true)
    {
        Level& l = levels_.back();
        const SparseMatrix& a = *l.A;
        const long n = a.rows();
        const std::vector<double> d = diagonalOf(a);
        prepareSmoother(l, d);
        for (auto* v : {&l.x, &l.b, &l.residual}) v->assign(std::size_t(n), 0.0);
        if (n <= coarseSize || levels_.size() == maxLevels) break;
        std::vector<long> agg;
        const std::vector<double> bound = strongBounds(a);
        const long nc = aggregate(a, bound, agg);
        if (nc == 0 || double(nc) > 0.9 * double(n)) break;  // no longer coarsening: solve here
        l.P = smoothedProlongator(a, d, bound, agg, nc);
        l.R = l.P.transpose();
        // A P's rows stay unsorted (only R reads them); the coarse matrix's are sorted.
        SparseMatrix coarse = multiply(l.R, multiply(a, l.P, false), true);
        levels_.emplace_back();
        levels_.back().own = std::move(coarse);
        levels_.back().A = &levels_.back().own;
    }
    const Eigen::SparseMatrix<double> last = *levels_.back().A;
    coarse_.compute(last);
    if (coarse_.info() != Eigen::Success)
        throw FatalError("GAMG: the coarsest of " + std::to_string(levels_.size()) + " levels (" + std::to_string(last.rows())
                         + " rows) could not be factorised: the pressure matrix is not positive definite");
    coarseRhs_.resize(last.rows());
}

void AggregationAmg::prepareSmoother(Level& l, const std::vector<double>& d)
{
    const long n = l.A->rows();
    l.inverseDiagonal.resize(std::size_t(n));
    for (long i = 0; i < n; ++i) l.inverseDiagonal[std::size_t(i)] = d[std::size_t(i)] != 0 ? 1 / d[std::size_t(i)] : 0;
    l.rho = spectralBound(*l.A, l.inverseDiagonal);
}

void AggregationAmg::refresh(const SparseMatrix& A)
{
    if (A.rows() != rows()) throw FatalError("GAMG: a kept hierarchy of " + std::to_string(rows()) + " rows refreshed with a matrix of " + std::to_string(A.rows()));
    if (levels_.size() == 1) return build(A);  // the direct solve of the last matrix is all there is
    Level& fine = levels_.front();
    fine.A = &A;
    prepareSmoother(fine, diagonalOf(A));
}

void AggregationAmg::renumber(const std::vector<long>& previousRow)
{
    const long n = rows();
    bool complete = long(previousRow.size()) == n;
    for (std::size_t r = 0; complete && r < previousRow.size(); ++r) complete = previousRow[r] >= 0 && previousRow[r] < n;
    if (!complete || levels_.size() <= 1) return levels_.clear();
    // Row r of the new prolongator is row previousRow[r] of the old, copied as it is (row-major:
    // a gather of whole rows, where Eigen's permutation product took 2% of the dam break's run).
    Level& fine = levels_.front();
    fine.P.makeCompressed();  // (a no-op for the products it is made of)
    const SparseMatrix& P = fine.P;
    SparseMatrix moved(n, P.cols());
    moved.resizeNonZeros(P.nonZeros());
    int* start = moved.outerIndexPtr();
    start[0] = 0;
    for (long r = 0; r < n; ++r)
    {
        const long from = previousRow[std::size_t(r)];
        const int begin = P.outerIndexPtr()[from], end = P.outerIndexPtr()[from + 1];
        std::copy(P.innerIndexPtr() + begin, P.innerIndexPtr() + end, moved.innerIndexPtr() + start[r]);
        std::copy(P.valuePtr() + begin, P.valuePtr() + end, moved.valuePtr() + start[r]);
        start[r + 1] = start[r] + (end - begin);
    }
    fine.P = std::move(moved);
    fine.R = fine.P.transpose();
}

double AggregationAmg::operatorComplexity() const
{
    double nz = 0;
    for (const Level& l : levels_) nz += double(l.A->nonZeros());
    return levels_.empty() ? 0 : nz / double(levels_.front().A->nonZeros());
}

void AggregationAmg::smooth(Level& l, bool zeroStart)
{
    const SparseMatrix& A = *l.A;
    const long n = A.rows();
    const double w = l.rho > 0 ? jacobiDamping / l.rho : 0;
    double* x = l.x.data();
    const double *b = l.b.data(), *invD = l.inverseDiagonal.data();
    if (zeroStart)
    {
#pragma omp parallel for schedule(static) if (threaded(n))
        for (long i = 0; i < n; ++i) x[i] = w * invD[i] * b[i];
        return;
    }
    double* dx = l.residual.data();
#pragma omp parallel for schedule(static) if (threaded(n))
    for (long i = 0; i < n; ++i) dx[i] = w * invD[i] * (b[i] - rowTimes(A, i, x));
#pragma omp parallel for schedule(static) if (threaded(n))
    for (long i = 0; i < n; ++i) x[i] += dx[i];
}

void AggregationAmg::cycle(std::size_t k)
{
    Level& l = levels_[k];
    const long n = l.A->rows();
    if (k + 1 == levels_.size())
    {
        for (long i = 0; i < n; ++i) coarseRhs_[i] = l.b[std::size_t(i)];
        const Eigen::VectorXd x = coarse_.solve(coarseRhs_);
        for (long i = 0; i < n; ++i) l.x[std::size_t(i)] = x[i];
        return;
    }
    smooth(l, true);
    Level& c = levels_[k + 1];
    const bool threads = threaded(n);
    double* r = l.residual.data();
#pragma omp parallel for schedule(static) if (threads)
    for (long i = 0; i < n; ++i) r[i] = l.b[std::size_t(i)] - rowTimes(*l.A, i, l.x.data());
    const long nc = c.A->rows();
#pragma omp parallel for schedule(static) if (threaded(nc))
    for (long i = 0; i < nc; ++i) c.b[std::size_t(i)] = rowTimes(l.R, i, r);
    cycle(k + 1);
#pragma omp parallel for schedule(static) if (threads)
    for (long i = 0; i < n; ++i) l.x[std::size_t(i)] += rowTimes(l.P, i, c.x.data());
    smooth(l, false);
}

void AggregationAmg::apply(const double* r, double* z)
{
    Level& fine = levels_.front();
    const long n = fine.A->rows();
    const bool threads = threaded(n);
#pragma omp parallel for schedule(static) if (threads)
    for (long i = 0; i < n; ++i) fine.b[std::size_t(i)] = r[i];
    cycle(0);
#pragma omp parallel for schedule(static) if (threads)
    for (long i = 0; i < n; ++i) z[i] = fine.x[std::size_t(i)];
}

}  // namespace sphdem
