// Fixed grains (label field `fixed` = 1, a rubble mound of held stones): they never move, under
// gravity, contacts or drag; a grain meets one as it meets a wall (the same restitution with the
// same stiffness, the moving grain's mass as the pair's); the water's drag on a fixed grain is
// still reported, as the fluid must feel the stone.

#include "DemTestCase.H"

#include <gtest/gtest.h>

using namespace sphdem;
using namespace sphdem::test;

namespace
{
const double d = 0.01, k = 5e4;  // the breakwater tutorial's gravel

std::string props(double e)
{
    return "contactModel { normal linear; tangential none; }\n"
           "grainGrain { stiffness " + std::to_string(k) + "; restitution " + std::to_string(e) + "; }\n"
           "grainWall  { stiffness " + std::to_string(k) + "; restitution " + std::to_string(e) + "; }\n";
}

void fix(DemTestCase<2>& c, std::size_t i)
{
    if (!c.grains.hasField("fixed")) c.grains.addField<label>("fixed", 0);
    c.grains.field<label>("fixed")[i] = 1;
}
}  // namespace

// A grain thrown at a fixed one at 0.5 m/s, no gravity: the fixed grain stays exactly where it
// was with zero velocity, and the moving one rebounds with v_out / v_in = e within 1% (the bound
// of the plane-restitution test: the discrete contact start and end at t_c/20), as from a wall.
TEST(DemFixedGrains, ReboundAsFromAWall)
{
    for (const double e : {0.3, 0.9})
    {
        DemTestCase<2> c;
        c.add(vec(0, 0), d);
        c.add(vec(d + 1e-6, 0), d, vec(-0.5, 0));
        fix(c, 0);
        DemSolver<2>& s = c.start(props(e));
        for (int step = 0; step < 400 && !(c.x(1).x() > d + 1e-6 && c.u(1).x() > 0); ++step) s.advance(s.contactTime() / 4);
        s.advance(s.contactTime());
        EXPECT_EQ(c.x(0), vec(0, 0)) << "the fixed grain moved";
        EXPECT_EQ(c.u(0), vec(0, 0));
        EXPECT_NEAR(c.u(1).x() / 0.5 / e, 1.0, 0.01) << "e = " << e;
    }
}

// A fixed grain under gravity with a grain resting on it and the water's drag on both: it stays
// put; the grain on top comes to rest on it (not through it: its centre stays a diameter above,
// less the overlap m g / k = 3e-4 d); the drag on the fixed grain is beta u (the fluid's
// velocity against a still stone) to round-off.
TEST(DemFixedGrains, HeldUnderGravityContactsAndDrag)
{
    DemTestCase<2> c;
    c.add(vec(0, 0), d);
    c.add(vec(0, d + 1e-4), d);
    fix(c, 0);
    DemSolver<2>& s = c.start(props(0.3), vec(0, -9.81));
    GrainLoads<2> loads;
    loads.dragCoefficient = {1e-3, 1e-3};
    loads.fluidVelocity = {vec(0.2, 0.1), vec(0, 0)};
    for (int step = 0; step < 2000; ++step) s.advance(1e-4, &loads);
    EXPECT_EQ(c.x(0), vec(0, 0));
    const double m = c.grains.field<scalar>("mass")[c.index(1)];
    EXPECT_NEAR(c.x(1).y(), d - m * 9.81 / k, 1e-3 * d);
    EXPECT_NEAR(std::abs(c.x(1).x()), 0, 1e-12) << "a grain straight on top stays on top";
    const Vector2 drag = loads.meanDrag[c.index(0)];
    EXPECT_NEAR(drag.x(), 1e-3 * 0.2, 1e-15);
    EXPECT_NEAR(drag.y(), 1e-3 * 0.1, 1e-15);
}
