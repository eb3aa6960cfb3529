// The Verlet skin (neighbourSkin) decides when the pair list is rebuilt and how many pairs apart
// it carries, never the forces: a listed pair apart adds exact zeros, each grain sums its pairs in
// the order of its partners' ids, and the sort by cell uses cells of its own size. So two runs
// that differ only in their skin end with the same bits, and a user may choose it for speed
// alone (doc/dem.md). Before the sort's cells were set apart from the skin, a coupled run with
// another skin parted by round-off (the grains' memory order orders the water's sums).

#include "DemTestCase.H"

#include <gtest/gtest.h>

#include <random>
#include <vector>

using namespace sphdem;
using namespace sphdem::test;

namespace
{

struct Outcome
{
    std::vector<Vector<2>> x, u;  // by grain id
    std::vector<label> order;     // the ids in memory order
    long rebuilds = 0;
};

// A loose block of 144 grains of mixed sizes, thrown sideways into a box under gravity: they fall,
// collide, slide and pile up over 0.1 s, with a sort by cell every 25 steps of 2 ms.
Outcome throwIntoBox(double skin)
{
    DemTestCase<2> c;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> size(2.0e-3, 2.7e-3), speed(-0.3, 0.3);
    for (int i = 0; i < 144; ++i)
        c.add(vec(0.01 + 3e-3 * (i % 12), 0.01 + 3e-3 * (i / 12)), size(rng), vec(0.5 + speed(rng), speed(rng)));
    c.start("contactModel { normal linear; tangential linear; rolling constantTorque; }\n"
            "grainGrain { collisionTime 1e-4; restitution 0.5; friction 0.5; rollingFriction 0.1; }\n"
            "grainWall { collisionTime 1e-4; restitution 0.5; friction 0.5; rollingFriction 0.1; }\n"
            "walls { tank { type box; min (0 0); max (0.06 0.2); side inside; } }\n"
            "neighbourSkin " + std::to_string(skin) + ";\n",
            vec(0, -9.81));
    for (long step = 0; step < 51; ++step)
    {
        c.solver->sortByCell(step);
        c.solver->advance(2e-3);
    }
    Outcome o;
    for (label id = 0; id < 144; ++id) o.x.push_back(c.x(id)), o.u.push_back(c.u(id));
    o.order.assign(c.grains.id().begin(), c.grains.id().end());
    o.rebuilds = c.timers.callsOf(c.timers.phase("DEM neighbour search"));
    return o;
}

}  // namespace

TEST(DemSkin, theSkinChangesTheRebuildsNotTheBits)
{
    const Outcome thin = throwIntoBox(0.05), thick = throwIntoBox(0.5);
    // The two runs must really rebuild on other schedules, or the test proves nothing.
    EXPECT_GT(thin.rebuilds, 3 * thick.rebuilds) << "rebuilds with skin 0.05: " << thin.rebuilds << ", 0.5: " << thick.rebuilds;
    // The grains moved (a pile, not the start): the comparison is of a flow, not of a rest state.
    EXPECT_GT((thin.x[0] - vec(0.01, 0.01)).norm(), 0.01);
    // The grains' memory order orders the water's sums in a coupled run (the grain terms of a
    // water particle's porosity, in the order the cell search meets them).
    EXPECT_EQ(thin.order, thick.order) << "the skin changed the sort by cell";
    for (std::size_t id = 0; id < thin.x.size(); ++id)
    {
        EXPECT_EQ(thin.x[id], thick.x[id]) << "grain id " << id << ": the skin changed its position";
        EXPECT_EQ(thin.u[id], thick.u[id]) << "grain id " << id << ": the skin changed its velocity";
    }
}
