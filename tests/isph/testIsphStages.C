// The stages of the ISPH step, each alone on a small particle set against what it must give
// exactly: the predictor under gravity (and with a point-implicit resistance), the pressure
// equation of still water above a floor (the hydrostatic pressure solves it), the corrected
// gradient of a linear pressure, and no shift on a perfect lattice.

#include "projection/IsphSolver.H"
#include "PeriodicWater.H"
#include "testHelpers.H"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

using namespace sphdem;
using namespace sphdem::test;

namespace
{

const double dx = 1e-3, rho = 1000, dt = 1e-4;
const Vector2 g(0, -9.81);

// The stages up to the free surface (the pair data at x* that the later stages read).
void toFreeSurface(IsphSolver<2>& solver)
{
    solver.beginStep(dt);
    solver.searchNeighbours();
    solver.predict(dt);
    solver.detectFreeSurface();
}

// A term giving a uniform porous medium with Ergun-like constants (a, b given).
struct UniformMedium : WaterTerm<2>
{
    double eps, inertia, a, b;
    std::vector<double> porosity;
    PorousCoefficients<2> c;
    UniformMedium(double eps, double inertia, double a, double b) : eps(eps), inertia(inertia), a(a), b(b) {}
    std::string name() const override { return "uniform"; }
    void update(ParticleSet<2>& water) override
    {
        const std::size_t n = water.size();
        porosity.assign(n, eps);
        c.porosity = &porosity;
        c.inertia.assign(n, inertia);
        c.viscosityFactor.assign(n, 1.0);
        c.linearResistance.assign(n, a);
        c.quadraticResistance.assign(n, b);
        c.solidVelocity.assign(n, Vector2::Zero());
    }
    const PorousCoefficients<2>* porousMedium() const override { return &c; }
};

// A floor at y = 0 of three layers of wall particles under water n wide (latticeWater), periodic
// along x (so the only boundaries are the floor and the free surface). The pressure equation is
// assembled at the predicted positions, where still water has fallen by dt^2 g: the floor is
// placed as far down, so that water and walls form one lattice there too.
ParticleSet<2> floorOf(int n)
{
    ParticleSet<2> walls("walls", ParticleKind::wall);
    auto& normal = walls.addField<Vector2>("wallNormal");
    auto& distance = walls.addField<scalar>("wallDistance");
    walls.append(std::size_t(3 * n));
    for (int i = 0; i < 3 * n; ++i)
    {
        const int layer = i / n;
        walls.position()[std::size_t(i)] = Vector2((i % n + 0.5) * dx, -(layer + 0.5) * dx) + dt * dt * g;
        normal[std::size_t(i)] = Vector2(0, 1);
        distance[std::size_t(i)] = (layer + 0.5) * dx;
    }
    return walls;
}

IsphSettings<2> floorSettings(int n, int m)
{
    IsphSettings<2> s = periodicSettings(n, dx, rho, 1e-6, g);
    s.densityRelaxation = 0;  // the divergence-free condition alone: its source is exactly zero here
    s.periodicDomain->lower = Vector2(0, -4 * dx);
    s.periodicDomain->upper = Vector2(n * dx, (m + 4) * dx);
    s.periodicDomain->periodic = {true, false};
    return s;
}

// Still water n wide and m deep on the floor, its pressure equation assembled.
struct StillWaterOnAFloor
{
    static constexpr int n = 12, m = 16;
    ParticleSet<2> water = latticeWater(n, m, dx, rho);
    const ParticleSet<2> walls = floorOf(n);
    PhaseTimers timers;
    IsphSolver<2> solver{water, &walls, floorSettings(n, m), tightPcg(), timers};
    StillWaterOnAFloor()
    {
        toFreeSurface(solver);
        solver.assemblePressure(dt);
    }
};

}  // namespace

// Uniform motion on a periodic lattice: the viscous sum of equal velocities is exactly zero, so
// u* = u + dt g to the last bit.
TEST(IsphStages, PredictorUnderGravityAlone)
{
    const int n = 10;
    ParticleSet<2> water = periodicWater(n, dx, rho);
    for (auto& u : water.field<Vector2>("U")) u = Vector2(0.03, -0.01);
    PhaseTimers timers;
    IsphSolver<2> solver(water, nullptr, periodicSettings(n, dx, rho, 1e-6, g), tightPcg(), timers);
    solver.beginStep(dt);
    solver.searchNeighbours();
    solver.predict(dt);
    for (const Vector2& uStar : solver.predictedVelocity()) EXPECT_EQ(uStar, Vector2(Vector2(0.03, -0.01) + dt * g));
}

// In a uniform medium the resistance is point-implicit: u* = (u + dt g / c_r) / D with
// D = 1 + dt eps (a + b eps |u|) / c_r, here with dt (a + b |u_r|) eps / c_r = 2.65, past an
// explicit step's stability limit of 2. The only difference from the formula is the order of
// round-off (1e-15).
TEST(IsphStages, PredictorResistanceIsPointImplicit)
{
    const int n = 10;
    const double eps = 0.4, cr = 1.51, a = 1e5, b = 2e3;
    const Vector2 u0(0.02, 0);
    ParticleSet<2> water = periodicWater(n, dx, rho);
    for (auto& u : water.field<Vector2>("U")) u = u0;
    UniformMedium medium(eps, cr, a, b);
    PhaseTimers timers;
    IsphSolver<2> solver(water, nullptr, periodicSettings(n, dx, rho, 1e-6, g), tightPcg(), timers);
    solver.addTerm(medium);
    solver.beginStep(dt);
    solver.searchNeighbours();
    solver.predict(dt);
    const double D = 1 + dt * eps * (a + b * eps * u0.norm()) / cr;
    const Vector2 expected = (u0 + dt * g / cr) / D;
    for (const Vector2& uStar : solver.predictedVelocity()) EXPECT_NEAR((uStar - expected).norm(), 0.0, 1e-15 * expected.norm());
    EXPECT_NEAR(solver.resistanceRate() * dt, D - 1, 1e-12);
    EXPECT_GT(D - 1, 2.0) << "the case must be stiffer than an explicit step allows";
}

// Still water on a floor: u* = dt g everywhere, so the divergence vanishes and the right-hand
// side is the floor's Neumann flux alone. The hydrostatic pressure rho g (y_s - y), zero at the
// free-surface particles (height y_s), must then satisfy every row whose support is full (water
// or floor): the floor's ghost pressures continue the hydrostatic field exactly. Round-off only:
// 1e-12 of a row's diagonal times rho g H. (Rows whose support the free surface cuts are not
// exact: they miss the support beyond the surface; the next test solves them.)
TEST(IsphStages, StillWaterOnAFloorIsHydrostatic)
{
    StillWaterOnAFloor still;
    ParticleSet<2>& water = still.water;
    IsphSolver<2>& solver = still.solver;
    const int n = StillWaterOnAFloor::n, m = StillWaterOnAFloor::m;
    const auto& surface = water.field<scalar>("freeSurface");
    double ys = 0;
    for (std::size_t i = 0; i < water.size(); ++i)
        if (surface[i] > 0) ys = std::max(ys, water.position()[i].y());
    for (std::size_t i = 0; i < water.size(); ++i)
        if (surface[i] > 0) { ASSERT_NEAR(water.position()[i].y(), ys, 1e-12) << "only the top layer is free surface"; }
    Eigen::VectorXd p(solver.pressureMatrix().rows());
    for (std::size_t i = 0; i < water.size(); ++i)
        if (solver.pressureRow(i) >= 0) p[solver.pressureRow(i)] = rho * -g.y() * (ys - water.position()[i].y());
    const Eigen::VectorXd residual = solver.pressureMatrix() * p - solver.pressureRhs();
    const double scale = solver.pressureMatrix().coeff(0, 0) * rho * -g.y() * m * dx;
    std::size_t checked = 0;
    for (std::size_t i = 0; i < water.size(); ++i)
        if (solver.pressureRow(i) >= 0 && water.position()[i].y() + solver.supportRadius() < ys + dx)
        {
            EXPECT_LT(std::abs(residual[solver.pressureRow(i)]), 1e-12 * scale) << "y = " << water.position()[i].y() / dx << " dx";
            ++checked;
        }
    EXPECT_EQ(checked, std::size_t(n * (m - 2)));  // the floor's rows among them
}

// The same still water solved: the free surface enters as the Dirichlet condition of the support
// each row misses, so every particle has a row and the pressure is that of its depth below a
// surface half a spacing above the top layer, rho g (y_s + dx/2 - y). The missing neighbours are
// mirror images (p = -p_i), which continues the linear field exactly only for the nearest ones,
// so the top rows read a little high: measured 0.14 rho g dx, the offset carried down to the
// floor. Bound: 0.2 rho g dx everywhere (the hard condition, p = 0 on the top layer, is 0.5 rho g
// dx off; missing neighbours at p = 0 instead of mirrored, 0.9), and the top layer at least
// 0.4 rho g dx (a hard zero fails it).
TEST(IsphStages, StillWaterPressureIsThatOfItsDepth)
{
    StillWaterOnAFloor still;
    ParticleSet<2>& water = still.water;
    IsphSolver<2>& solver = still.solver;
    const int m = StillWaterOnAFloor::m;
    solver.solvePressure(dt);
    solver.correct(dt);
    ASSERT_EQ(solver.nPressureRows(), water.size()) << "every particle has a pressure row";
    const double ys = (m - 0.5) * dx + dt * dt * g.y(), rhoG = rho * -g.y();
    double worst = 0;
    for (std::size_t i = 0; i < water.size(); ++i)
    {
        const double y = water.position()[i].y() + dt * dt * g.y(), p = water.field<scalar>("p")[i];
        worst = std::max(worst, std::abs(p - rhoG * (ys + 0.5 * dx - y)));
        if (y > ys - 0.5 * dx) { EXPECT_GT(p, 0.4 * rhoG * dx) << "top layer at x = " << water.position()[i].x() / dx << " dx"; }
    }
    EXPECT_LT(worst, 0.2 * rhoG * dx);
}

// The corrected gradient is exact for a linear pressure wherever its moment matrix is regular,
// the block's edges included: u = u* - dt grad p / rho0 with grad p = G to round-off (1e-9).
TEST(IsphStages, CorrectedGradientOfALinearPressure)
{
    const int n = 10;
    ParticleSet<2> water = periodicWater(n, dx, rho);
    IsphSettings<2> settings = periodicSettings(n, dx, rho, 0, Vector2::Zero());
    settings.periodicDomain.reset();  // a free block: its edges cut the supports
    settings.pressureGradient = PressureGradient::corrected;
    PhaseTimers timers;
    IsphSolver<2> solver(water, nullptr, settings, tightPcg(), timers);
    toFreeSurface(solver);
    const Vector2 G(2e3, -5e3);
    for (std::size_t i = 0; i < water.size(); ++i) water.field<scalar>("p")[i] = 1e4 + G.dot(water.position()[i]);
    solver.applyPressureGradient(dt);
    for (const Vector2& u : water.field<Vector2>("U")) EXPECT_NEAR((u + dt / rho * G).norm(), 0.0, 1e-9 * dt / rho * G.norm());
}

// The conservative gradient and the divergence it is the adjoint of are exact, on a lattice, for
// linear fields: a block in linear motion u = A x with a linear pressure, at particles whose
// support the block fills. Bound 1e-3 relative: the predicted positions are the lattice deformed
// by dt A (1e-4 here); the sums without their lattice normalisation are 2.6% weak (h = 1.3 dx).
TEST(IsphStages, ConservativeGradientAndItsDivergenceOfLinearFields)
{
    const int n = 14;
    ParticleSet<2> water = periodicWater(n, dx, rho);
    IsphSettings<2> settings = periodicSettings(n, dx, rho, 0, Vector2::Zero());
    settings.periodicDomain.reset();  // a free block
    settings.densityRelaxation = 0;
    ASSERT_EQ(settings.pressureGradient, PressureGradient::conservative) << "the default";
    Tensor<2> A;
    A << 0.6, -0.3, 0.5, 0.4;  // [1/s]: divergence 1 / s
    for (std::size_t i = 0; i < water.size(); ++i) water.field<Vector2>("U")[i] = A * water.position()[i];
    PhaseTimers timers;
    IsphSolver<2> solver(water, nullptr, settings, tightPcg(), timers);
    toFreeSurface(solver);
    solver.assemblePressure(dt);
    const Vector2 G(2e3, -5e3);
    for (std::size_t i = 0; i < water.size(); ++i) water.field<scalar>("p")[i] = 1e4 + G.dot(water.position()[i]);
    solver.applyPressureGradient(dt);
    const double inner = solver.supportRadius(), outer = n * dx - inner;
    std::size_t checked = 0;
    for (std::size_t i = 0; i < water.size(); ++i)
    {
        const Vector2 x = water.position()[i];
        if (x.minCoeff() < inner || x.maxCoeff() > outer) continue;
        const double divergence = -solver.pressureRhs()[solver.pressureRow(i)] * dt / rho;  // rhs = -rho0 div u* / dt
        EXPECT_NEAR(divergence, A.trace(), 1e-3 * A.trace()) << "at " << x.transpose() / dx << " dx";
        const Vector2 gradP = (solver.predictedVelocity()[i] - water.field<Vector2>("U")[i]) * rho / dt;
        EXPECT_NEAR((gradP - G).norm(), 0.0, 1e-3 * G.norm()) << "at " << x.transpose() / dx << " dx";
        ++checked;
    }
    EXPECT_GE(checked, std::size_t(36));
}

// On a perfect periodic lattice the concentration gradient vanishes by symmetry: no particle is
// shifted (round-off: 1e-12 of a spacing; a shift of a bias would be of order 0.1 dx).
TEST(IsphStages, ShiftingOfAPerfectLatticeIsZero)
{
    const int n = 10;
    ParticleSet<2> water = periodicWater(n, dx, rho);
    for (auto& u : water.field<Vector2>("U")) u = Vector2(0.1, 0.05);
    PhaseTimers timers;
    IsphSolver<2> solver(water, nullptr, periodicSettings(n, dx, rho, 1e-6, Vector2::Zero(), 2.0), tightPcg(), timers);
    toFreeSurface(solver);
    solver.shift(dt);
    for (const Vector2& dr : solver.shifts()) EXPECT_LT(dr.norm(), 1e-12 * dx);
}

// Two terms cannot both own the water's porosity: the step stops, naming one of them.
TEST(IsphStages, TwoPorousMediaAreRefused)
{
    ParticleSet<2> water = periodicWater(6, dx, rho);
    UniformMedium first(0.5, 1.3, 0, 0), second(0.6, 1.2, 0, 0);
    PhaseTimers timers;
    IsphSolver<2> solver(water, nullptr, periodicSettings(6, dx, rho, 1e-6, g), tightPcg(), timers);
    solver.addTerm(first);
    solver.addTerm(second);
    EXPECT_NE(errorOf([&] { solver.step(dt); }).find("two terms of the water define its porous medium"), std::string::npos);
}

// The porous step is the terms' to switch on, not a field's: water that carries a porosity field
// (from setPorosity, or an earlier coupled run) but has no term steps as clear water, bit for bit,
// as setPorosity's warning says it will without constant/porosityProperties.
TEST(IsphStages, APorosityFieldWithoutATermIsClearWater)
{
    const int n = 10;
    std::array<ParticleSet<2>, 2> water{periodicWater(n, dx, rho), periodicWater(n, dx, rho)};
    water[1].addField<scalar>("porosity", 0.5);
    for (auto& m : water[1].field<scalar>("mass")) m *= 0.5;  // eps rho V0, as setPorosity leaves them
    PhaseTimers timers;
    std::vector<IsphSolver<2>> solvers;
    for (auto& w : water)
    {
        for (std::size_t i = 0; i < w.size(); ++i) w.field<Vector2>("U")[i] = Vector2(0.01 * std::sin(2 * M_PI * w.position()[i].y() / (n * dx)), 0);
        solvers.emplace_back(w, nullptr, periodicSettings(n, dx, rho, 1e-4, g), tightPcg(), timers);
    }
    for (int k = 0; k < 5; ++k)
        for (auto& s : solvers) s.step(dt);
    for (std::size_t i = 0; i < water[0].size(); ++i)
    {
        ASSERT_EQ(water[0].position()[i], water[1].position()[i]) << i;
        ASSERT_EQ(water[0].field<Vector2>("U")[i], water[1].field<Vector2>("U")[i]) << i;
    }
}
