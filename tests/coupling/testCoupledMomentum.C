// Momentum of water plus grains through whole coupled steps (SphDemCoupling: porosity, loads,
// DEM sub-cycles with the drag implicit per sub-step and grain contacts, the reaction spread to
// the water): without gravity, walls and pressure forces nothing acts from outside, so the total
// momentum sum m_a u_a + sum m_s v_s / d_s (2D: per unit depth, a grain a sphere in a slab d
// thick) must not change. Bound: 1e-10 of the momentum scale per step; the exchange is built to
// cancel to round-off (the DEM accumulates exactly the impulses it applies, the reaction weights
// of a grain sum to one), so anything larger is a lost or double-counted force.
// The water's own pressure and viscous sums are not part of this: with a porosity that varies
// they conserve the mixture's momentum only to discretisation accuracy (doc/coupling.md).

#include "dictionary/Dictionary.H"
#include "step/SphDemCoupling.H"
#include "testHelpers.H"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace sphdem;

namespace
{
const double rho = 1000, nu = 1e-6, dx = 3e-3, d = 2.7e-3;

ParticleSet<2> water()
{
    ParticleSet<2> w("water", ParticleKind::fluid);
    auto& m = w.addField<scalar>("mass");
    w.addField<scalar>("p");
    auto& u = w.addField<Vector2>("U");
    const int n = 20;
    w.append(std::size_t(n * n));
    for (int k = 0; k < n * n; ++k)
    {
        const Vector2 x((k % n + 0.5) * dx, (k / n + 0.5) * dx);
        w.position()[std::size_t(k)] = x;
        m[std::size_t(k)] = rho * dx * dx;
        u[std::size_t(k)] = Vector2(0.2 * std::sin(50 * x.y()), 0.1 * std::cos(70 * x.x()));
    }
    return w;
}

// Two blocks of touching grains moving into each other (contacts) through the water (drag).
ParticleSet<2> grains()
{
    ParticleSet<2> g("grains", ParticleKind::grain);
    auto& u = g.addField<Vector2>("U");
    auto& dd = g.addField<scalar>("d");
    auto& m = g.addField<scalar>("mass");
    for (int block = 0; block < 2; ++block)
        for (int j = 0; j < 6; ++j)
            for (int i = 0; i < 6; ++i)
            {
                const std::size_t k = g.append(1);
                g.position()[k] = Vector2(0.012 + block * 6 * d + (i + 0.5 * (j % 2)) * d, 0.02 + j * std::sqrt(3.0) / 2 * d);
                u[k] = Vector2(block == 0 ? 0.3 : -0.3, 0.05 * j);
                dd[k] = d;
                m[k] = 2500 * M_PI / 6 * d * d * d;
            }
    return g;
}

Vector2 momentum(const ParticleSet<2>& w, const ParticleSet<2>& g, double& scale)
{
    Vector2 P = Vector2::Zero();
    scale = 0;
    for (std::size_t a = 0; a < w.size(); ++a)
    {
        const Vector2 pa = w.field<scalar>("mass")[a] * w.field<Vector2>("U")[a];
        P += pa, scale += pa.norm();
    }
    for (std::size_t i = 0; i < g.size(); ++i)
    {
        const Vector2 pi = g.field<scalar>("mass")[i] / g.field<scalar>("d")[i] * g.field<Vector2>("U")[i];
        P += pi, scale += pi.norm();
    }
    return P;
}
}  // namespace

TEST(CoupledMomentum, ExchangeAndContactsConserveTheTotal)
{
    const auto dir = test::scratchDirectory("coupledMomentum");
    std::filesystem::create_directories(dir / "constant");
    std::ofstream(dir / "constant" / "couplingProperties")
        << "dragModel DiFelice;\ncouplingLength 3;\nforces { pressureGradient no; buoyancy no; }\n";
    ParticleSet<2> w = water();
    ParticleSet<2> g = grains();
    PhaseTimers timers;
    DemSolver<2> dem(g, DemSettings<2>::parse(Dictionary::parse(
                            "contactModel { normal linear; tangential linear; rolling none; }\n"
                            "grainGrain { collisionTime 2e-4; restitution 0.5; friction 0.3; }\n", "demProperties")),
                     Vector2::Zero(), dir, 0.0, timers);
    SphDemCoupling<2> coupling(dir, g, rho, nu, Vector2::Zero(), timers);
    EXPECT_GT(coupling.fillPores(w, g), 0u);
    auto& u = w.field<Vector2>("U");
    const double dt = 2e-4;
    double worst = 0, scale = 0;
    std::size_t contacts = 0;
    Vector2 before = momentum(w, g, scale);
    for (int step = 0; step < 50; ++step)
    {
        coupling.advance(w, dem, dt);
        contacts = std::max(contacts, dem.nGrainContacts());
        // What the ISPH predictor does with the reaction (its own sums left out), then the move.
        for (std::size_t a = 0; a < w.size(); ++a)
        {
            u[a] += dt * (*coupling.acceleration())[a];
            w.position()[a] += dt * u[a];
        }
        const Vector2 after = momentum(w, g, scale);
        worst = std::max(worst, (after - before).norm() / scale);
        before = after;
    }
    std::cout << "largest momentum change per step: " << worst << " of the momentum scale; up to " << contacts
              << " grain contacts\n";
    EXPECT_GT(contacts, 0u);  // the blocks met: contacts were part of it
    EXPECT_LT(worst, 1e-10);
}

// A porosity floor above the bed's own porosity (hexagonal slab spheres: 0.395) would clamp the
// whole bed: refused at the fresh start, naming the file and the entry.
TEST(CoupledMomentum, FloorAboveTheBedsPorosityIsRefused)
{
    const auto dir = test::scratchDirectory("coupledFloor");
    std::filesystem::create_directories(dir / "constant");
    std::ofstream(dir / "constant" / "couplingProperties") << "dragModel DiFelice;\ncouplingLength 3;\nminPorosity 0.45;\n";
    ParticleSet<2> w = water();
    ParticleSet<2> g = grains();
    PhaseTimers timers;
    SphDemCoupling<2> coupling(dir, g, rho, nu, Vector2::Zero(), timers);
    const std::string e = test::errorOf([&] { coupling.fillPores(w, g); });
    EXPECT_NE(e.find("couplingProperties"), std::string::npos) << e;
    EXPECT_NE(e.find("minPorosity 0.45 lies above the grains' porosity"), std::string::npos) << e;
}
