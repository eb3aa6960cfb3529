// The unified equation in the ISPH solver against analytic results: a periodic block of constant
// porosity driven by a body force reaches the Darcy-Forchheimer velocity (a + b U) U = g, for
// Darcy- and Forchheimer-dominated forcing and eps in {0.4, 0.6, 0.9}, also when the resistance is
// far too stiff for an explicit step (eps 0.2, d 0.5 mm); and eps = 1 is the clear-water solver
// bit for bit.

#include "PorousMediumTerm.H"
#include "projection/IsphSolver.H"
#include "PeriodicWater.H"
#include "testHelpers.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace sphdem;
using namespace sphdem::test;

namespace
{

const double dx = 1e-3, rho = 1000, nu = 1e-6;

// Porous fields as setPorosity leaves them: the medium's porosity, and the water mass eps rho V0.
void setPorous(PorousMediumTerm<2>& medium, ParticleSet<2>& water)
{
    medium.update(water);
    for (std::size_t i = 0; i < water.size(); ++i)
        water.field<scalar>("mass")[i] = water.field<scalar>("porosity")[i] * rho * dx * dx;
}

// A uniform medium: one grid cell pair covering the box.
PorousMedium<2> uniformMedium(double eps, double d50)
{
    PorosityField<2> f;
    f.origin = Vector2::Constant(-1);
    f.spacing = 10;
    f.points = {2, 2};
    f.porosity.assign(4, eps);
    f.d50.assign(4, d50);
    f.defaultPorosity = eps, f.defaultD50 = d50;
    return PorousMedium<2>(Dictionary::parse("resistanceModel Ergun;", "constant/porosityProperties"), f);
}

}  // namespace

// Steady superficial velocity against (a + b U) U = G with Ergun's a, b. The block is uniform, so
// the only error is the time integration's: the point-implicit step must have the exact steady
// state whatever dt K is. 2% is the bound; the run is 12 relaxation times (at least 30
// steps: a step of several relaxation times removes only 1/(1 + dt rate) of the start-up).
TEST(PorousFlow, DarcyForchheimerVelocityInAPeriodicBlock)
{
    struct Case { double eps, d, G; const char* regime; };
    const Case cases[] = {{0.4, 1e-3, 0.1, "Darcy"}, {0.6, 1e-3, 0.1, "Darcy"}, {0.9, 2e-4, 0.1, "Darcy"},
                          {0.4, 1e-2, 10, "Forchheimer"}, {0.6, 1e-2, 10, "Forchheimer"}, {0.9, 1e-2, 10, "Forchheimer"},
                          {0.2, 5e-4, 1, "stiff"}};
    for (const Case& c : cases)
    {
        const int n = 12;
        ParticleSet<2> water = periodicWater(n, dx, rho);
        PorousMediumTerm<2> medium(uniformMedium(c.eps, c.d), nu);
        setPorous(medium, water);
        PhaseTimers timers;
        IsphSolver<2> solver(water, nullptr, periodicSettings(n, dx, rho, nu, Vector2(c.G, 0)), tightPcg(), timers);
        solver.addTerm(medium);
        const PorousLocal l = medium.medium().local(c.eps, c.d, nu);
        const double a = l.resistance.a, b = l.resistance.b;
        const double U = (-a + std::sqrt(a * a + 4 * b * c.G)) / (2 * b);
        const double rate = c.eps / l.inertia * (a + 2 * b * U);  // linearised relaxation rate
        const double dt = std::min(1e-3, 0.1 * 1.3 * dx * c.eps / U), steps = std::max(30.0, std::ceil(12 / rate / dt));
        for (int k = 0; k < steps; ++k) solver.step(dt);
        // The particles move with the pore velocity u; Darcy-Forchheimer is for the superficial eps u.
        double mean = 0, spread = 0;
        for (const auto& u : water.field<Vector2>("U")) mean += c.eps * u.x() / (n * n);
        for (const auto& u : water.field<Vector2>("U")) spread = std::max(spread, std::abs(c.eps * u.x() - mean) + std::abs(u.y()));
        EXPECT_NEAR(mean / U, 1.0, 0.02) << c.regime << " eps " << c.eps;
        EXPECT_LT(spread, 1e-6 * U) << "the block moves as one";
        std::cout << c.regime << " eps " << c.eps << ", d " << c.d << ": superficial U " << mean << " m/s (Darcy-Forchheimer " << U
                  << ", error " << 100 * (mean / U - 1) << "%), a U / b U^2 = " << a / (b * U) << ", dt K eps/c_r = "
                  << dt * solver.resistanceRate() << '\n';
    }
}

// A shear wave in a periodic box, viscous: with porosity 1 in every field the solver repeats the
// clear-water run to the last bit (every porous factor is then exactly 1 or 0).
TEST(PorousFlow, PorosityOneIsTheClearWaterSolverBitForBit)
{
    const int n = 16;
    std::array<ParticleSet<2>, 2> water{periodicWater(n, dx, rho), periodicWater(n, dx, rho)};
    PorousMediumTerm<2> medium(uniformMedium(1.0, 1e-3), nu);
    setPorous(medium, water[1]);
    for (auto& w : water)
        for (std::size_t i = 0; i < w.size(); ++i)
            w.field<Vector2>("U")[i] = Vector2(0.01 * std::sin(2 * M_PI * w.position()[i].y() / (n * dx)), 0.002 * std::cos(2 * M_PI * w.position()[i].x() / (n * dx)));
    PhaseTimers timers;
    IsphSettings<2> settings = periodicSettings(n, dx, rho, nu, Vector2(0, 0));
    settings.nu = 1e-4;
    IsphSolver<2> clear(water[0], nullptr, settings, tightPcg(), timers), porous(water[1], nullptr, settings, tightPcg(), timers);
    porous.addTerm(medium);
    for (int k = 0; k < 50; ++k)
    {
        clear.step(1e-4);
        porous.step(1e-4);
    }
    for (std::size_t i = 0; i < water[0].size(); ++i)
    {
        ASSERT_EQ(water[0].position()[i], water[1].position()[i]) << i;
        ASSERT_EQ(water[0].field<Vector2>("U")[i], water[1].field<Vector2>("U")[i]) << i;
        ASSERT_EQ(water[0].field<scalar>("p")[i], water[1].field<scalar>("p")[i]) << i;
    }
}
