#pragma once
// Candidate grain pairs (a Verlet list: centres closer than R_i + R_j + skin) with the tangential
// spring of each pair stored alongside, so between rebuilds the history needs no lookup. A
// rebuild carries the springs over by the pair's persistent ids. Each grain also gets the list of
// its pairs, so that the forces are gathered per grain in parallel without atomics and every
// pair force enters both grains as the same number with opposite signs (momentum to round-off).

#include "contact/ContactBodies.H"
#include "grains/Spin.H"
#include "neighbours/CellList.H"
#include "neighbours/PairList.H"

#include <cstdint>
#include <vector>

namespace sphdem
{

// The box around the positions x, its upper corner moved out by `margin` (a cell list over it
// then has room for one more cell; positions outside are clamped into the edge cells anyway).
template<int Dim>
Domain<Dim> enclosingDomain(const std::vector<Vector<Dim>>& x, double margin);

template<int Dim>
struct GrainPairs
{
    std::vector<unsigned> first, second;        // candidate pairs, first < second (indices, or ids: rebuild)
    std::vector<Vector<Dim>> spring;            // tangential history per candidate
    std::vector<ContactBodies> bodies;          // per candidate, set by the solver after each rebuild
    std::vector<Vector<Dim>> force;             // on `first` (the reaction acts on `second`)
    std::vector<Spin<Dim>> torqueFirst, torqueSecond;
    std::vector<char> touching;
    // Pairs of grain g: entries[start[g] .. start[g+1]), each 2 c + (g is second).
    std::vector<std::size_t> start;
    std::vector<std::size_t> entries;

    std::size_t size() const { return first.size(); }

    // Rebuilds from positions x and radii r with the given skin; the springs start at zero and
    // are carried over by save() before (and before any reordering of the grains) and restore() after.
    // With `ids`, each pair's first grain is the one of lower id, so that two processes that
    // both hold a pair evaluate it with the same operands in the same order (the same bits), and
    // each grain's entries are in the order of its partners' ids, so that its force sums the
    // same numbers in the same order however the grains are indexed or distributed;
    // pairs of two grains at or above `owned` (two ghosts, whose forces are their owners') are left out.
    void rebuild(const std::vector<Vector<Dim>>& x, const std::vector<double>& r, double skin,
                 const std::vector<label>* ids = nullptr, std::size_t owned = std::size_t(-1));

    // Springs of touching pairs, keyed by ids (for restarts and rebuilds). A pair's spring is
    // the slip of `first` against `second` and changes sign with their order; saved, it is the
    // lower id's against the higher's, so that it survives a reordering of the grains (the sort
    // by cell, a decomposition) that puts the pair the other way round.
    struct Saved
    {
        std::vector<std::uint64_t> keys;   // sorted
        std::vector<Vector<Dim>> springs;  // of the lower id against the higher
    };
    // Only pairs with a grain of index below `below` (a process's own grains, not two ghosts).
    Saved save(const std::vector<label>& ids, std::size_t below = std::size_t(-1)) const;
    void restore(const Saved& saved, const std::vector<label>& ids);

    static std::uint64_t key(label a, label b);

private:
    void sortEntriesByPartnerId(const std::vector<label>& ids);

    CellList<Dim> cells_;
    PairList pairs_;
};

extern template Domain<2> enclosingDomain<2>(const std::vector<Vector<2>>&, double);
extern template Domain<3> enclosingDomain<3>(const std::vector<Vector<3>>&, double);
extern template struct GrainPairs<2>;
extern template struct GrainPairs<3>;

}  // namespace sphdem
