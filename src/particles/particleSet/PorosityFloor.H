#pragma once
// How much of a water set sits at a porosity floor: the particles whose porosity field was
// clamped to it (the coupling sets eps = max(floor, the water's share of the mixture), so those
// read the floor exactly) and their share of the set's mass. Read by the coupling's step report
// and the porosityStatistics function object.

#include "ParticleSet.H"

#include <cstddef>

namespace sphdem
{

struct PorosityFloorShare
{
    std::size_t count = 0;
    double massFraction = 0;
};

template<int Dim>
PorosityFloorShare atPorosityFloor(const ParticleSet<Dim>& water, double floor)
{
    PorosityFloorShare share;
    if (!water.hasField("porosity") || water.size() == 0) return share;
    const auto& eps = water.template field<scalar>("porosity");
    const auto& m = water.template field<scalar>("mass");
    double atFloor = 0, total = 0;
    for (std::size_t a = 0; a < water.size(); ++a)
    {
        total += m[a];
        if (eps[a] <= floor) ++share.count, atFloor += m[a];
    }
    share.massFraction = total > 0 ? atFloor / total : 0;
    return share;
}

}  // namespace sphdem
