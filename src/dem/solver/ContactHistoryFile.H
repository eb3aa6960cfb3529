#pragma once
// <time>/<grains>/contactHistory: the tangential springs of the contacts that exist when a time is
// written, keyed by grain ids (not indices), so that a restart, a reordering or a decomposition
// into subdomains keeps every contact's history with its grains.

#include "primitives/Vector.H"

#include <array>
#include <filesystem>
#include <vector>

namespace sphdem
{

template<int Dim>
struct ContactHistoryFile
{
    std::vector<std::array<label, 2>> grainPairs;  // ids of touching grains
    std::vector<Vector<Dim>> grainPairSprings;       // of the lower id against the higher
    std::vector<std::array<label, 3>> wallContacts;  // grain id, wall index, feature
    std::vector<Vector<Dim>> wallContactSprings;

    // Pair springs are of the lower id against the higher (`pairSprings lowerIdFirst;`). Files
    // written before that entry hold each spring of the grain first in memory, that is in the
    // set's written order: `inFileOrder` is that order's ids, to turn them the same way.
    bool lowerIdFirst = true;

    void write(const std::filesystem::path& file) const;
    // FatalError naming the file and entry when its lists do not match or an id pair is not
    // (lower, higher) of ids >= 0, or is listed twice.
    static ContactHistoryFile read(const std::filesystem::path& file);
    // Turns the springs of a file written before `pairSprings` to the lower id's against the
    // higher; `inFileOrder` are the grains' ids in the order the set was written with it.
    void orientByIds(const std::vector<label>& inFileOrder);

    // The contacts that involve a grain `owned` says is kept (a pair when either grain is).
    template<class Owned>
    ContactHistoryFile subset(Owned owned) const;
    // Adds `other`'s contacts that are not already present (a pair held by the subdomains of both
    // its grains is kept once) and sorts the lists by their keys.
    void merge(const ContactHistoryFile& other);
};

template<int Dim>
template<class Owned>
ContactHistoryFile<Dim> ContactHistoryFile<Dim>::subset(Owned owned) const
{
    ContactHistoryFile part;
    for (std::size_t k = 0; k < grainPairs.size(); ++k)
        if (owned(grainPairs[k][0]) || owned(grainPairs[k][1]))
            part.grainPairs.push_back(grainPairs[k]), part.grainPairSprings.push_back(grainPairSprings[k]);
    for (std::size_t k = 0; k < wallContacts.size(); ++k)
        if (owned(wallContacts[k][0]))
            part.wallContacts.push_back(wallContacts[k]), part.wallContactSprings.push_back(wallContactSprings[k]);
    return part;
}

extern template struct ContactHistoryFile<2>;
extern template struct ContactHistoryFile<3>;

}  // namespace sphdem
