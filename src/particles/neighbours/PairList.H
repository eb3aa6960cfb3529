#pragma once
// Neighbour pairs in compressed-row form: the neighbours j of particle i are
// neighbours[offsets[i] .. offsets[i+1]). Built once per step and shared by every sweep of that
// step (density, pressure matrix pattern, forces), so the distance tests are paid once.
// The list is "full" (j is listed under i and i under j): sweeps over i need no atomics.

#include "CellList.H"

#include <vector>

namespace sphdem
{

struct PairList
{
    std::vector<std::size_t> offsets{0};
    std::vector<unsigned> neighbours;
    // Scratch of the builders, kept to avoid allocation per step: each query's neighbour count,
    // where they start in its thread's buffer (transposePairs: each thread's fill positions), and
    // the queries binned by cell.
    std::vector<unsigned> counts;
    std::vector<std::size_t> bufferStart;
    std::vector<unsigned> queryCell, queryStart, queriesByCell;

    std::size_t nParticles() const { return offsets.size() - 1; }
    std::size_t nPairs() const { return neighbours.size(); }
    std::size_t begin(std::size_t i) const { return offsets[i]; }
    std::size_t end(std::size_t i) const { return offsets[i + 1]; }
};

// Pairs (i, j) with |x_i - x_j| < radius between the query positions and the particles in
// `cells` (built from `target`). With `sameSet` the pair (i, i) is left out. The neighbours of i
// are listed cell by cell in the order CellList::forNeighbourCells visits them, ascending within
// a cell.
template<int Dim>
void buildPairList(const std::vector<Vector<Dim>>& query, const std::vector<Vector<Dim>>& target,
                   const CellList<Dim>& cells, double radius, bool sameSet, PairList& pairs);

// The pairs (i, j) of `pairs` whose j lies in [first, first + n), turned round: out lists under
// each k < n the queries i that found first + k, in ascending i. (The coupling finds grain ->
// water pairs so in the water -> water-and-grains list it has built, without a second search.)
void transposePairs(const PairList& pairs, std::size_t first, std::size_t n, PairList& out);

extern template void buildPairList<2>(const std::vector<Vector<2>>&, const std::vector<Vector<2>>&,
                                      const CellList<2>&, double, bool, PairList&);
extern template void buildPairList<3>(const std::vector<Vector<3>>&, const std::vector<Vector<3>>&,
                                      const CellList<3>&, double, bool, PairList&);

}  // namespace sphdem
