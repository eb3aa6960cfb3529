// The solver's handling of water it does not solve for (an inlet's buffer) and of a blow-up:
// imposed water enters the pressure equation as Dirichlet values and moves exactly as given; a
// non-finite state stops the step with NonFiniteState naming the particles, at their positions
// before the step.

#include "error/NonFiniteState.H"
#include "projection/IsphSolver.H"
#include "PeriodicWater.H"
#include "testHelpers.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace sphdem;
using namespace sphdem::test;

namespace
{
const double dx = 1e-3, rho = 1000;
const int n = 12;

// A band of three columns of the box given (velocity, pressure).
ImposedWater<2> band(const ParticleSet<2>& water, const Vector2& velocity, double pressure)
{
    ImposedWater<2> imposed;
    imposed.imposed.assign(water.size(), 0);
    imposed.velocity.assign(water.size(), velocity);
    imposed.pressure.assign(water.size(), pressure);
    for (std::size_t i = 0; i < water.size(); ++i) imposed.imposed[i] = water.position()[i].x() < 3 * dx;
    return imposed;
}

// No gravity, so every pressure is free but for the imposed ones; shifting on, so that the
// buffer's exemption from it is tested.
IsphSolver<2> solverFor(ParticleSet<2>& water, PhaseTimers& timers)
{
    return IsphSolver<2>(water, nullptr, periodicSettings(n, dx, rho, 1e-6, Vector2::Zero(), 0.1), tightPcg(), timers);
}
}  // namespace

// A band of three columns held still at p = 123 Pa: with no source anywhere the pressure
// equation's solution is 123 Pa everywhere (to the solver's 1e-12; a Dirichlet term of the wrong
// sign or size gives anything else), and nothing moves.
TEST(ImposedWater, DirichletPressureFillsAStillBox)
{
    ParticleSet<2> water = periodicWater(n, dx, rho);
    PhaseTimers timers;
    IsphSolver<2> solver = solverFor(water, timers);
    const ImposedWater<2> imposed = band(water, Vector2::Zero(), 123.0);
    solver.setImposedWater(&imposed);
    const auto x0 = water.position();
    solver.step(1e-4);
    for (std::size_t i = 0; i < water.size(); ++i)
    {
        EXPECT_NEAR(water.field<scalar>("p")[i], 123.0, 1e-6) << i;
        EXPECT_NEAR((water.position()[i] - x0[i]).norm(), 0.0, 1e-15) << i;
    }
}

// The band moving at (0.1, 0.02) m/s: its particles move by exactly dt u (no pressure gradient,
// no shifting) and keep that velocity.
TEST(ImposedWater, MovesExactlyAsGiven)
{
    ParticleSet<2> water = periodicWater(n, dx, rho);
    PhaseTimers timers;
    IsphSolver<2> solver = solverFor(water, timers);
    const ImposedWater<2> imposed = band(water, Vector2(0.1, 0.02), 0.0);
    solver.setImposedWater(&imposed);
    const auto x0 = water.position();
    const double dt = 1e-3;
    solver.step(dt);
    for (std::size_t i = 0; i < water.size(); ++i)
        if (imposed.imposed[i])
        {
            EXPECT_NEAR((water.position()[i] - x0[i] - dt * Vector2(0.1, 0.02)).norm(), 0.0, 1e-15) << i;
            EXPECT_EQ(water.field<Vector2>("U")[i], Vector2(0.1, 0.02)) << i;
        }
}

// A particle with a non-finite velocity: the step throws NonFiniteState for set 'water' naming
// it, and every particle is back where it was before the step.
TEST(ImposedWater, NonFiniteStateNamesTheParticles)
{
    ParticleSet<2> water = periodicWater(n, dx, rho);
    PhaseTimers timers;
    IsphSolver<2> solver = solverFor(water, timers);
    const std::size_t bad = 77;
    water.field<Vector2>("U")[bad] = Vector2(std::nan(""), 0);
    const auto x0 = water.position();
    try
    {
        solver.step(1e-4);
        FAIL() << "no NonFiniteState";
    }
    catch (const NonFiniteState& e)
    {
        EXPECT_EQ(e.set(), "water");
        EXPECT_NE(std::find(e.particles().begin(), e.particles().end(), bad), e.particles().end()) << e.what();
        EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
    }
    for (std::size_t i = 0; i < water.size(); ++i) EXPECT_EQ(water.position()[i], x0[i]) << i;
}
