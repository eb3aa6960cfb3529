// IsphSolver::sortByCell: the water reordered by the cells of the neighbour search carries every
// field with its particle, lies in cell order, and steps as the unsorted water does (to round-off:
// only the order of the sums changes).

#include "neighbours/CellList.H"
#include "projection/IsphSolver.H"
#include "PeriodicWater.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <numeric>
#include <random>

using namespace sphdem;
using namespace sphdem::test;

namespace
{
const double dx = 1e-3, rho = 1000, pi = 3.14159265358979323846;
const int n = 16;

// A Taylor-Green vortex of 1 cm/s on the periodic box, in shuffled order (as water is after it
// has moved for a while).
ParticleSet<2> shuffledVortex()
{
    ParticleSet<2> water = periodicWater(n, dx, rho);
    const double k = 2 * pi / (n * dx);
    for (std::size_t i = 0; i < water.size(); ++i)
    {
        const Vector2& x = water.position()[i];
        water.field<Vector2>("U")[i] = 0.01 * Vector2(std::sin(k * x.x()) * std::cos(k * x.y()), -std::cos(k * x.x()) * std::sin(k * x.y()));
    }
    std::vector<std::size_t> order(water.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), std::mt19937(7));
    water.reorder(order);
    return water;
}

std::map<label, std::pair<Vector2, Vector2>> byId(const ParticleSet<2>& water)
{
    std::map<label, std::pair<Vector2, Vector2>> state;
    for (std::size_t i = 0; i < water.size(); ++i) state[water.id()[i]] = {water.position()[i], water.field<Vector2>("U")[i]};
    return state;
}
}  // namespace

TEST(SortByCell, FieldsTravelWithTheirParticlesInCellOrder)
{
    ParticleSet<2> water = shuffledVortex();
    PhaseTimers timers;
    IsphSolver<2> solver(water, nullptr, periodicSettings(n, dx, rho, 1e-6, Vector2::Zero()), tightPcg(), timers);
    const auto before = byId(water);
    solver.sortByCell();
    EXPECT_EQ(byId(water), before);  // the same particles, each with its own position and velocity
    // In the order of cells of the search's size (1.1 support radii) over the periodic box.
    CellList<2> cells;
    cells.build(water.position(), 1.1 * solver.supportRadius(), *periodicSettings(n, dx, rho, 1e-6, Vector2::Zero()).periodicDomain);
    for (std::size_t i = 1; i < water.size(); ++i)
        EXPECT_LE(cells.cellOf(water.position()[i - 1]), cells.cellOf(water.position()[i])) << i;
}

// Three steps of the vortex, sorted before each step or never: each particle ends at the same
// place with the same velocity. The difference is the round-off of sums taken in another order,
// carried through the pressure solve (to 1e-12) and three steps: measured 0 m and 2e-18 m/s;
// the bounds are a millionth of a spacing per step and of the vortex's speed, far
// below any error of the method and far above round-off.
TEST(SortByCell, SortedWaterStepsAsUnsortedWater)
{
    ParticleSet<2> sorted = shuffledVortex(), unsorted = shuffledVortex();
    PhaseTimers timers;
    const auto settings = periodicSettings(n, dx, rho, 1e-6, Vector2::Zero());
    IsphSolver<2> a(sorted, nullptr, settings, tightPcg(), timers), b(unsorted, nullptr, settings, tightPcg(), timers);
    for (int step = 0; step < 3; ++step)
    {
        a.sortByCell();
        a.step(1e-3);
        b.step(1e-3);
    }
    const auto sa = byId(sorted), sb = byId(unsorted);
    double dxMax = 0, duMax = 0;
    for (const auto& [id, state] : sa)
    {
        dxMax = std::max(dxMax, (state.first - sb.at(id).first).norm());
        duMax = std::max(duMax, (state.second - sb.at(id).second).norm());
    }
    EXPECT_LT(dxMax, 1e-6 * dx);
    EXPECT_LT(duMax, 1e-6 * 0.01);
    std::cout << "sorted against unsorted after 3 steps: " << dxMax << " m, " << duMax << " m/s\n";
}
