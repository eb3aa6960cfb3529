#include "PairList.H"

#include <algorithm>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace sphdem
{

template<int Dim>
void buildPairList(const std::vector<Vector<Dim>>& query, const std::vector<Vector<Dim>>& target,
                   const CellList<Dim>& cells, double radius, bool sameSet, PairList& pairs)
{
    const std::size_t n = query.size();
    const double r2 = radius * radius;
    const Domain<Dim>& domain = cells.domain();
    const auto& cellStart = cells.cellStart();
    const auto& members = cells.particles();
    pairs.offsets.resize(n + 1);
    pairs.counts.resize(n);

    // Each thread fills its own contiguous block of particles into a buffer kept across calls,
    // then the blocks are concatenated: one distance test per candidate, no atomics.
    static thread_local std::vector<unsigned> buffer;
    int nThreads = 1;
#ifdef _OPENMP
    nThreads = omp_get_max_threads();
#endif
    std::vector<std::size_t> blockSize(std::size_t(nThreads) + 1, 0);
#pragma omp parallel num_threads(nThreads)
    {
        int t = 0;
#ifdef _OPENMP
        t = omp_get_thread_num();
#endif
        const std::size_t first = n * std::size_t(t) / std::size_t(nThreads);
        const std::size_t last = n * std::size_t(t + 1) / std::size_t(nThreads);
        buffer.clear();
        for (std::size_t i = first; i < last; ++i)
        {
            const Vector<Dim>& xi = query[i];
            const std::size_t before = buffer.size();
            cells.forNeighbourCells(cells.cellCoordinates(xi), [&](long c) {
                for (unsigned k = cellStart[std::size_t(c)]; k < cellStart[std::size_t(c) + 1]; ++k)
                {
                    const unsigned j = members[k];
                    if (sameSet && j == i) continue;
                    const Vector<Dim> d = domain.displacement(xi, target[j]);
                    if (d.squaredNorm() < r2) buffer.push_back(j);
                }
            });
            pairs.counts[i] = unsigned(buffer.size() - before);
        }
        blockSize[std::size_t(t) + 1] = buffer.size();
#pragma omp barrier
#pragma omp single
        {
            for (int b = 0; b < nThreads; ++b) blockSize[std::size_t(b) + 1] += blockSize[std::size_t(b)];
            pairs.neighbours.resize(blockSize[std::size_t(nThreads)]);
        }
        std::copy(buffer.begin(), buffer.end(), pairs.neighbours.begin() + long(blockSize[std::size_t(t)]));
        std::size_t offset = blockSize[std::size_t(t)];
        for (std::size_t i = first; i < last; ++i)
        {
            pairs.offsets[i] = offset;
            offset += pairs.counts[i];
        }
    }
    pairs.offsets[n] = pairs.neighbours.size();
}

void transposePairs(const PairList& pairs, std::size_t first, std::size_t n, PairList& out)
{
    out.counts.assign(n, 0);
    for (unsigned j : pairs.neighbours)
        if (j >= first && j - first < n) ++out.counts[j - first];
    out.offsets.resize(n + 1);
    out.offsets[0] = 0;
    for (std::size_t k = 0; k < n; ++k) out.offsets[k + 1] = out.offsets[k] + out.counts[k];
    out.neighbours.resize(out.offsets[n]);
    std::fill(out.counts.begin(), out.counts.end(), 0u);  // now the fill position of each k
    for (std::size_t i = 0; i < pairs.nParticles(); ++i)
        for (std::size_t q = pairs.begin(i); q < pairs.end(i); ++q)
        {
            const unsigned j = pairs.neighbours[q];
            if (j >= first && j - first < n)
            {
                const std::size_t k = j - first;
                out.neighbours[out.offsets[k] + out.counts[k]++] = unsigned(i);
            }
        }
}

template void buildPairList<2>(const std::vector<Vector<2>>&, const std::vector<Vector<2>>&, const CellList<2>&,
                               double, bool, PairList&);
template void buildPairList<3>(const std::vector<Vector<3>>&, const std::vector<Vector<3>>&, const CellList<3>&,
                               double, bool, PairList&);

}  // namespace sphdem
