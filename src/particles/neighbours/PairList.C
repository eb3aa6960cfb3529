#include "PairList.H"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace sphdem
{

namespace
{
int threadCount()
{
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

int threadNumber()
{
#ifdef _OPENMP
    return omp_get_thread_num();
#else
    return 0;
#endif
}

// The contiguous block [first, last) of n items that the calling thread takes, split over the
// team it is in (which may be smaller than threadCount(): OMP_DYNAMIC, OMP_THREAD_LIMIT).
std::pair<std::size_t, std::size_t> threadBlock(std::size_t n)
{
    std::size_t team = 1;
#ifdef _OPENMP
    team = std::size_t(omp_get_num_threads());
#endif
    const std::size_t t = std::size_t(threadNumber());
    return {n * t / team, n * (t + 1) / team};
}

// The candidates of one cell's queries: the particles of the cells around it, their coordinates
// gathered into one contiguous array per direction (so the distance loops run over unit-stride
// memory and vectorise), with the squared distances of the query at hand.
template<int Dim>
struct Candidates
{
    std::vector<unsigned> index;
    std::array<std::vector<double>, Dim> coordinate;
    std::vector<double> distance2;

    void gather(const CellList<Dim>& cells, const std::vector<Vector<Dim>>& target, const std::array<long, Dim>& cell)
    {
        index.clear();
        const auto& cellStart = cells.cellStart();
        const auto& members = cells.particles();
        cells.forNeighbourCells(cell, [&](long c) {
            index.insert(index.end(), members.begin() + cellStart[std::size_t(c)], members.begin() + cellStart[std::size_t(c) + 1]);
        });
        for (int k = 0; k < Dim; ++k)
        {
            coordinate[k].resize(index.size());
            for (std::size_t m = 0; m < index.size(); ++m) coordinate[k][m] = target[index[m]][k];
        }
        distance2.resize(index.size());
    }

    // Appends to `out` the candidates closer to x than sqrt(r2) (other than `self`), in order.
    void select(const Vector<Dim>& x, const Domain<Dim>& domain, double r2, unsigned self, std::vector<unsigned>& out)
    {
        const std::size_t n = index.size();
        double* d2 = distance2.data();
        for (std::size_t m = 0; m < n; ++m) d2[m] = 0;
        for (int k = 0; k < Dim; ++k)
        {
            const double* c = coordinate[k].data();
            const double xk = x[k];
            if (domain.periodic[k])
            {
                const double L = domain.upper[k] - domain.lower[k];
                for (std::size_t m = 0; m < n; ++m)
                {
                    double d = xk - c[m];
                    d -= L * std::round(d / L);  // the minimum image, as Domain::displacement takes it
                    d2[m] += d * d;
                }
            }
            else
                for (std::size_t m = 0; m < n; ++m) d2[m] += (xk - c[m]) * (xk - c[m]);
        }
        // Branch-free compaction: about one candidate in seven is a neighbour, a branch on each
        // would mostly mispredict.
        const std::size_t before = out.size();
        out.resize(before + n);
        unsigned* o = out.data() + before;
        std::size_t found = 0;
        for (std::size_t m = 0; m < n; ++m)
        {
            o[found] = index[m];
            found += std::size_t(d2[m] < r2 && index[m] != self);
        }
        out.resize(before + found);
    }
};
}  // namespace

template<int Dim>
void buildPairList(const std::vector<Vector<Dim>>& query, const std::vector<Vector<Dim>>& target,
                   const CellList<Dim>& cells, double radius, bool sameSet, PairList& pairs)
{
    const std::size_t n = query.size();
    const double r2 = radius * radius;
    constexpr unsigned none = ~0u;

    // The queries binned into the same cells (a counting sort), so that each cell's candidates
    // are gathered once for all the queries in it.
    const std::size_t nCells = cells.nCells();
    pairs.queryCell.resize(n);
#pragma omp parallel for schedule(static)
    for (long i = 0; i < long(n); ++i) pairs.queryCell[std::size_t(i)] = unsigned(cells.cellOf(query[std::size_t(i)]));
    pairs.queryStart.assign(nCells + 1, 0);
    for (std::size_t i = 0; i < n; ++i) ++pairs.queryStart[pairs.queryCell[i] + 1];
    for (std::size_t c = 0; c < nCells; ++c) pairs.queryStart[c + 1] += pairs.queryStart[c];
    pairs.queriesByCell.resize(n);
    {
        std::vector<unsigned>& fill = pairs.counts;  // the fill position of each cell, for now
        fill.assign(pairs.queryStart.begin(), pairs.queryStart.end() - 1);
        for (std::size_t i = 0; i < n; ++i) pairs.queriesByCell[fill[pairs.queryCell[i]]++] = unsigned(i);
    }

    // Each thread takes a contiguous range of the binned queries and fills its own buffer, kept
    // across calls; then the offsets are summed and each thread copies its neighbours into place.
    static thread_local std::vector<unsigned> threadBuffer;
    static thread_local Candidates<Dim> threadCandidates;
    pairs.offsets.resize(n + 1);
    pairs.counts.resize(n);
    pairs.bufferStart.resize(n);
#pragma omp parallel
    {
        const auto [first, last] = threadBlock(n);
        // (bound once: each use of a thread_local in a shared library is a call)
        std::vector<unsigned>& buffer = threadBuffer;
        Candidates<Dim>& candidates = threadCandidates;
        buffer.clear();
        unsigned gathered = none;
        for (std::size_t k = first; k < last; ++k)
        {
            const unsigned i = pairs.queriesByCell[k];
            if (pairs.queryCell[i] != gathered)
            {
                gathered = pairs.queryCell[i];
                candidates.gather(cells, target, cells.cellCoordinates(query[i]));
            }
            pairs.bufferStart[i] = buffer.size();
            candidates.select(query[i], cells.domain(), r2, sameSet ? i : none, buffer);
            pairs.counts[i] = unsigned(buffer.size() - pairs.bufferStart[i]);
        }
#pragma omp barrier
#pragma omp single
        {
            pairs.offsets[0] = 0;
            for (std::size_t i = 0; i < n; ++i) pairs.offsets[i + 1] = pairs.offsets[i] + pairs.counts[i];
            pairs.neighbours.resize(pairs.offsets[n]);
        }
        for (std::size_t k = first; k < last; ++k)
        {
            const unsigned i = pairs.queriesByCell[k];
            std::copy_n(buffer.begin() + long(pairs.bufferStart[i]), pairs.counts[i], pairs.neighbours.begin() + long(pairs.offsets[i]));
        }
    }
}

void transposePairs(const PairList& pairs, std::size_t first, std::size_t n, PairList& out)
{
    // Each thread counts, then fills, the pairs of its own contiguous range of queries; thread t's
    // entries under k follow those of threads before it, so every list stays ascending in i and the
    // result is the same on any number of threads.
    const std::size_t nq = pairs.nParticles();
    const int nThreads = threadCount();
    std::vector<std::size_t>& slot = out.bufferStart;  // per thread and k: its count, then its fill position
    slot.assign(std::size_t(nThreads) * n, 0);
    out.offsets.resize(n + 1);
    const auto inRange = [&](unsigned j) { return j >= first && j - first < n; };
#pragma omp parallel num_threads(nThreads)
    {
        const auto [begin, end] = threadBlock(nq);
        std::size_t* mine = slot.data() + std::size_t(threadNumber()) * n;
        for (std::size_t q = pairs.offsets[begin]; q < pairs.offsets[end]; ++q)
            if (inRange(pairs.neighbours[q])) ++mine[pairs.neighbours[q] - first];
#pragma omp barrier
#pragma omp single
        {
            std::size_t position = 0;
            for (std::size_t k = 0; k < n; ++k)
            {
                out.offsets[k] = position;
                for (int s = 0; s < nThreads; ++s)
                {
                    const std::size_t count = slot[std::size_t(s) * n + k];
                    slot[std::size_t(s) * n + k] = position;
                    position += count;
                }
            }
            out.offsets[n] = position;
            out.neighbours.resize(position);
        }
        for (std::size_t i = begin; i < end; ++i)
            for (std::size_t q = pairs.begin(i); q < pairs.end(i); ++q)
            {
                const unsigned j = pairs.neighbours[q];
                if (inRange(j)) out.neighbours[mine[j - first]++] = unsigned(i);
            }
    }
}

template void buildPairList<2>(const std::vector<Vector<2>>&, const std::vector<Vector<2>>&, const CellList<2>&,
                               double, bool, PairList&);
template void buildPairList<3>(const std::vector<Vector<3>>&, const std::vector<Vector<3>>&, const CellList<3>&,
                               double, bool, PairList&);

}  // namespace sphdem
