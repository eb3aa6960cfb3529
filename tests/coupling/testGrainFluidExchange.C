// The water at the grains and the grains' reaction on the water: in still water a submerged grain
// feels its buoyancy rho g V_s (from -V_s grad p: no separate buoyancy exists to be counted twice),
// a grain half out of the water about half of it, a grain above the water nothing; the water's
// velocity is interpolated at the grain; the drag coefficient is the model's, scaled by the wetted
// fraction; walls count as filled space, so a grain on the floor is under water; the transmissive
// drag summed over a bed, edges included, is the unified equation's resistance on its water; the
// reaction spread to the water sums to minus the grains' drag to round-off.

#include "exchange/GrainFluidExchange.H"
#include "porosity/GrainPorosity.H"
#include "testHelpers.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace sphdem;

namespace
{
const double rho = 1000, nu = 1e-6, g = 9.81, dx = 3e-3, H = 33 * dx, d = 2.7e-3;  // H on the lattice

// Still water to H on a lattice, hydrostatic pressure, and a linear velocity field
// u = (0.1 + 2y, 0.5x) that a Shepard interpolation reproduces in the bulk.
ParticleSet<2> water()
{
    ParticleSet<2> w("water", ParticleKind::fluid);
    auto& m = w.addField<scalar>("mass");
    auto& p = w.addField<scalar>("p");
    auto& u = w.addField<Vector2>("U");
    const int n = int(H / dx);
    w.append(std::size_t(n * n));
    for (int k = 0; k < n * n; ++k)
    {
        const Vector2 x((k % n + 0.5) * dx, (k / n + 0.5) * dx);
        w.position()[std::size_t(k)] = x;
        m[std::size_t(k)] = rho * dx * dx;
        p[std::size_t(k)] = rho * g * (H - x.y());
        u[std::size_t(k)] = Vector2(0.1 + 2 * x.y(), 0.5 * x.x());
    }
    return w;
}

ParticleSet<2> grains(const std::vector<Vector2>& x)
{
    ParticleSet<2> s("grains", ParticleKind::grain);
    s.addField<scalar>("d", d);
    s.addField<Vector2>("U");
    s.append(x.size());
    s.position() = x;
    return s;
}

// Three layers of wall particles (3 dx > h_c) under the water's floor and left of its left side,
// that one rising 4 dx above the water.
ParticleSet<2> floorAndLeftWall()
{
    std::vector<Vector2> x;
    const int n = int(H / dx);
    for (int layer = 0; layer < 3; ++layer)
    {
        for (int k = -3; k < n; ++k) x.emplace_back((k + 0.5) * dx, -(layer + 0.5) * dx);
        for (int k = 0; k < n + 4; ++k) x.emplace_back(-(layer + 0.5) * dx, (k + 0.5) * dx);
    }
    ParticleSet<2> w("walls", ParticleKind::wall);
    w.append(x.size());
    w.position() = x;
    return w;
}

std::unique_ptr<DragModel> stokes()
{
    return DragModel::New(Dictionary::parse("dragModel Stokes;", "constant/couplingProperties"), nullptr, rho, nu);
}
}  // namespace

// The least-squares pressure gradient is exact for the linear hydrostatic field, deep or at the
// surface (round-off bound 1e-9). Deep the wetted fraction is 1 (the lattice's Shepard sum, 1%),
// so the force is rho g V_s. With the grain's centre on the water's top edge the water fills half
// the kernel (measured 0.499; bound 2%, the lattice's Shepard error) and the force is half the
// buoyancy. Above the water (farther than h_c): nothing.
TEST(GrainFluidExchange, BuoyancyDeepAtAndAboveTheSurface)
{
    const ParticleSet<2> w = water();
    const ParticleSet<2> s = grains({Vector2(0.05, 0.05), Vector2(0.05, H), Vector2(0.05, H + 4 * d)});
    const auto model = stokes();
    GrainFluidExchange<2> exchange(3 * d, *model, rho);
    GrainLoads<2> loads;
    exchange.interpolate(w, s, loads);
    const double Vs = M_PI / 6 * d * d * d, buoyancy = rho * g * Vs;
    const auto& theta = exchange.wettedFraction();
    std::cout << "wetted fraction deep / surface / above: " << theta[0] << " / " << theta[1] << " / " << theta[2]
              << "; vertical force over rho g V_s: " << loads.force[0].y() / buoyancy << " / " << loads.force[1].y() / buoyancy
              << " / " << loads.force[2].y() / buoyancy << '\n';
    EXPECT_NEAR(theta[0], 1, 0.01);
    EXPECT_NEAR(loads.force[0].y() / buoyancy, theta[0], 1e-9);
    EXPECT_NEAR(loads.force[0].x() / buoyancy, 0, 1e-9);
    EXPECT_NEAR(theta[1], 0.5, 0.01);
    EXPECT_NEAR(loads.force[1].y() / buoyancy, theta[1], 1e-9);
    EXPECT_EQ(theta[2], 0);
    EXPECT_EQ(loads.force[2].norm(), 0);
    EXPECT_EQ(loads.dragCoefficient[2], 0);
}

// The water velocity at a submerged grain: Shepard interpolation of u = (0.1 + 2y, 0.5x) on a
// lattice symmetric about the grain is exact to round-off; off the lattice's symmetry it carries
// the Shepard error, bounded here by 0.5% of |u|. The drag coefficient is Stokes' times theta.
TEST(GrainFluidExchange, WaterVelocityAndDragAtAGrain)
{
    const ParticleSet<2> w = water();
    const Vector2 xg(0.0512, 0.0437);
    const ParticleSet<2> s = grains({xg});
    const auto model = stokes();
    GrainFluidExchange<2> exchange(3 * d, *model, rho);
    GrainLoads<2> loads;
    exchange.interpolate(w, s, loads);
    const Vector2 exact(0.1 + 2 * xg.y(), 0.5 * xg.x());
    EXPECT_LT((loads.fluidVelocity[0] - exact).norm(), 0.005 * exact.norm()) << loads.fluidVelocity[0].transpose();
    EXPECT_NEAR(loads.dragCoefficient[0], exchange.wettedFraction()[0] * 3 * M_PI * rho * nu * d, 1e-15);
}

// The reaction: each grain's drag is spread with weights that sum to one, so the water's total
// momentum change is minus the grains' (2D: per unit depth, F / d) to round-off.
TEST(GrainFluidExchange, ReactionConservesMomentum)
{
    const ParticleSet<2> w = water();
    const ParticleSet<2> s = grains({Vector2(0.03, 0.02), Vector2(0.031, 0.021), Vector2(0.07, 0.098), Vector2(0.05, 0.2)});
    const auto model = stokes();
    GrainFluidExchange<2> exchange(3 * d, *model, rho);
    GrainLoads<2> loads;
    exchange.interpolate(w, s, loads);
    loads.meanDrag = {Vector2(1e-4, -2e-4), Vector2(-3e-5, 5e-5), Vector2(2e-4, 1e-4), Vector2(1, 1)};
    std::vector<Vector2> acceleration(w.size(), Vector2::Zero());
    exchange.spreadReaction(w, loads, acceleration);
    Vector2 water = Vector2::Zero(), grain = Vector2::Zero();
    for (std::size_t a = 0; a < w.size(); ++a) water += w.field<scalar>("mass")[a] * acceleration[a];
    for (std::size_t i = 0; i < 3; ++i) grain += loads.meanDrag[i] / d;  // the fourth is out of the water
    EXPECT_LT((water + grain).norm(), 1e-12 * grain.norm()) << (water + grain).transpose();
}

// A grain resting on the floor under water, and one in the corner there, are fully wetted: the
// walls fill the part of the kernel the water does not (without them the floor grain's wetted
// fraction is 0.76, and its buoyancy 24% short). One at the surface beside the side wall is
// half wetted, like one at the surface in open water (bound 2%, the lattice's Shepard error).
TEST(GrainFluidExchange, WallsCountAsFilledSpace)
{
    const ParticleSet<2> w = water(), walls = floorAndLeftWall();
    const ParticleSet<2> s = grains({Vector2(0.05, d / 2), Vector2(d / 2, d / 2), Vector2(d / 2, H)});
    const auto model = stokes();
    GrainFluidExchange<2> exchange(3 * d, *model, rho);
    GrainLoads<2> loads;
    exchange.interpolate(w, s, loads);
    const double withoutWalls = exchange.wettedFraction()[0];
    exchange.setWalls(&walls, dx * dx);
    exchange.interpolate(w, s, loads);
    const auto& theta = exchange.wettedFraction();
    const double buoyancy = rho * g * M_PI / 6 * d * d * d;
    std::cout << "wetted fraction on the floor without walls " << withoutWalls << ", with: floor " << theta[0] << ", corner "
              << theta[1] << ", surface beside the wall " << theta[2] << "; floor grain's force over rho g V_s "
              << loads.force[0].y() / buoyancy << '\n';
    EXPECT_LT(withoutWalls, 0.8);
    EXPECT_NEAR(theta[0], 1, 0.02);
    EXPECT_NEAR(theta[1], 1, 0.02);
    EXPECT_NEAR(theta[2], 0.5, 0.02);
    EXPECT_NEAR(loads.force[0].y() / buoyancy, 1, 0.02);
}

// The transmissive drag on a block of grains in a uniform seepage (the block's edges inside the
// water, where the porosity varies within h_c) against the unified equation's resistance on the
// water, sum_a V_a eps_a rho (a + b u_a) u_a with u_a = eps_a s at each particle's own porosity:
// the two must agree as a real bed's drag and the resistance of its water are one force. The
// closure averaged over the water (the exchange) meets it within 0.5% (measured 0.13%: the
// lattice's Shepard error at the edges). Ergun's closure at the porosity interpolated at each grain
// is convex-averaged away at the edges (its a ~ (1 - eps)/eps per grain) and falls short by 2.0% on
// this block of 12 x 14 grains, more on a thinner one: asserted beyond 1%.
TEST(GrainFluidExchange, TransmissiveDragOverABedIsTheWatersResistance)
{
    ParticleSet<2> w = water();
    std::vector<Vector2> x;
    for (int k = 0; k < 14; ++k)
        for (int i = 0; i < 12; ++i) x.emplace_back(0.03 + (i + 0.5 * (k % 2)) * d, 0.03 + k * std::sqrt(3.0) / 2 * d);
    const ParticleSet<2> s = grains(x);
    auto& eps = w.addField<scalar>("porosity", 1.0);
    GrainPorosity<2>(3 * d, 0.2).fromLattice(w, s, rho, eps);
    const double slip = 0.05;
    for (std::size_t a = 0; a < w.size(); ++a)
    {
        w.field<scalar>("mass")[a] *= eps[a];
        w.field<Vector2>("U")[a] = Vector2(0, slip);
    }
    const Dictionary coupling = Dictionary::parse("dragModel transmissive;", "constant/couplingProperties");
    const Dictionary porosity = Dictionary::parse("resistanceModel Ergun;", "constant/porosityProperties");
    const auto model = DragModel::New(coupling, &porosity, rho, nu);
    const auto closure = ResistanceModel::New(porosity);
    GrainFluidExchange<2> exchange(3 * d, *model, rho);
    GrainLoads<2> loads;
    exchange.interpolate(w, s, loads);
    double onGrains = 0, atGrainPorosity = 0, onWater = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        onGrains += loads.dragCoefficient[i] * slip / d;  // per unit depth
        atGrainPorosity += exchange.wettedFraction()[i] * model->coefficient({exchange.porosityAtGrains()[i], d, slip}) * slip / d;
    }
    for (std::size_t a = 0; a < w.size(); ++a)
    {
        const ResistanceCoefficients r = closure->coefficients(std::min(eps[a], 1 - 1e-9), d, nu);
        const double u = eps[a] * slip, volume = w.field<scalar>("mass")[a] / (eps[a] * rho);
        onWater += volume * eps[a] * rho * (r.a + r.b * u) * u;
    }
    std::cout << "drag on the grains over the resistance on the water: averaged closure " << onGrains / onWater
              << ", closure at the grains' porosity " << atGrainPorosity / onWater << '\n';
    EXPECT_NEAR(onGrains / onWater, 1, 0.005);
    EXPECT_LT(atGrainPorosity / onWater, 0.99);
}
