// Porosity from grains against packings of known porosity: a hexagonal pack of slab spheres in 2D
// (eps = 1 - pi/(3 sqrt 3) = 0.3954) and a simple cubic pack of spheres in 3D (1 - pi/6 = 0.4764),
// in the bulk and where the water ends (a floor, a wall or the free surface cuts the kernel: the
// Shepard factor must keep the grains there at the mixture's weight, not at half of it); no grains
// give eps = 1 exactly; the floor eps_min holds.

#include "particleSet/GrainVolume.H"
#include "porosity/GrainPorosity.H"
#include "testHelpers.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace sphdem;

namespace
{
const double rho = 1000, d = 2.7e-3, dx = 3e-3;

template<int Dim>
ParticleSet<Dim> waterLattice(const Vector<Dim>& lower, const Vector<Dim>& upper)
{
    ParticleSet<Dim> water("water", ParticleKind::fluid);
    auto& m = water.template addField<scalar>("mass");
    std::array<int, Dim> n;
    long total = 1;
    for (int k = 0; k < Dim; ++k) n[std::size_t(k)] = int(std::floor((upper[k] - lower[k]) / dx)), total *= n[std::size_t(k)];
    water.append(std::size_t(total));
    for (long p = 0; p < total; ++p)
    {
        long rest = p;
        Vector<Dim> x;
        for (int k = 0; k < Dim; ++k)
        {
            x[k] = lower[k] + (double(rest % n[std::size_t(k)]) + 0.5) * dx;
            rest /= n[std::size_t(k)];
        }
        water.position()[std::size_t(p)] = x;
        m[std::size_t(p)] = rho * std::pow(dx, Dim);
    }
    return water;
}

template<int Dim>
ParticleSet<Dim> grainSet(const std::vector<Vector<Dim>>& x)
{
    ParticleSet<Dim> grains("grains", ParticleKind::grain);
    grains.template addField<scalar>("d", d);
    grains.append(x.size());
    grains.position() = x;
    return grains;
}

// Hexagonal rows of touching grains filling [0, L] x [0, H].
std::vector<Vector2> hexagonalPack(double L, double H)
{
    std::vector<Vector2> x;
    for (int k = 0; d / 2 + k * std::sqrt(3.0) / 2 * d < H; ++k)
        for (int i = 0; d / 2 + i * d + (k % 2) * d / 2 < L; ++i) x.emplace_back(d / 2 + i * d + (k % 2) * d / 2, d / 2 + k * std::sqrt(3.0) / 2 * d);
    return x;
}

template<int Dim>
std::vector<double> porosity(const ParticleSet<Dim>& water, const ParticleSet<Dim>& grains)
{
    GrainPorosity<Dim> model(3 * d, 0.1);
    std::vector<double> eps(water.size(), 1.0);
    model.fromLattice(water, grains, rho, eps);
    return eps;
}

// The solid volume the water sees, sum_a V_a (1 - eps_a), over the grains' own: where the water
// ends (a floor, a wall, the free surface) the Shepard factor must keep the grains at the
// mixture's weight, or this falls short by the cut half-kernels.
template<int Dim>
double solidSeenOverSolid(const ParticleSet<Dim>& water, const ParticleSet<Dim>& grains, const std::vector<double>& eps)
{
    double seen = 0, solid = 0;
    for (std::size_t a = 0; a < water.size(); ++a) seen += std::pow(dx, Dim) * (1 - eps[a]);
    for (double di : grains.template field<scalar>("d")) solid += solidVolume<Dim>(di);
    return seen / solid;
}

// The bulk of a pack (farther than h_c from the ends of the block [0, L]^Dim): mean within 1% of
// the exact porosity, each particle within 2%. Returns the solid volume seen over the grains'.
template<int Dim>
double checkAgainstPack(const char* name, const ParticleSet<Dim>& water, const ParticleSet<Dim>& grains,
                        const std::vector<double>& eps, double L, double exact)
{
    double mean = 0, worst = 0;
    int n = 0;
    for (std::size_t a = 0; a < water.size(); ++a)
    {
        const Vector<Dim>& x = water.position()[a];
        if (x.minCoeff() > 3 * d && x.maxCoeff() < L - 3 * d) mean += eps[a], ++n, worst = std::max(worst, std::abs(eps[a] / exact - 1));
    }
    mean /= n;
    const double seen = solidSeenOverSolid<Dim>(water, grains, eps);
    std::cout << name << ": interior eps mean " << mean << " (exact " << exact << "), worst interior " << 100 * worst
              << "%; solid volume seen by the water / grains' " << seen << "\n";
    EXPECT_NEAR(mean / exact, 1, 0.01) << name;
    EXPECT_LT(worst, 0.02) << name;
    return seen;
}
}  // namespace

// The kernel holds about 30 grains (h_c = 3d): the estimate of a hexagonal pack on a water
// lattice unrelated to it scatters by the grains' discreteness. Bounds: the mean of the interior
// within 1% and every interior particle within 2% (measured 0.6%); within h_c of one end of the
// block (a floor, a wall, the free surface), where the Shepard factor divides by the part of the
// kernel the mixture fills, the solid volume the water sees within 3% of the grains' (measured
// 2.1% short, mostly at the corners; without the Shepard factor 4.8% short). Next to the ends the
// estimate is up to 32% above the bulk porosity: no grain centre lies within d/2 of them, as in
// real packs, whose porosity rises toward a wall.
TEST(GrainPorosity, HexagonalPackOfSlabSpheres)
{
    const double L = 0.1;
    const ParticleSet<2> water = waterLattice<2>(Vector2(0, 0), Vector2(L, L));
    const ParticleSet<2> grains = grainSet<2>(hexagonalPack(L, L));
    const double exact = 1 - M_PI / (3 * std::sqrt(3.0));
    const std::vector<double> eps = porosity<2>(water, grains);
    const double seen = checkAgainstPack<2>("hexagonal pack", water, grains, eps, L, exact);
    EXPECT_NEAR(seen, 1, 0.03);
}

// Simple cubic pack of spheres; the kernel holds about 110 grains: interior mean within 1%, each
// interior particle within 2%. (The solid volume seen is printed, not bounded: in a block only 12
// grains wide the edges and corners, where kernels are less than a quarter filled, dominate.)
TEST(GrainPorosity, SimpleCubicPackOfSpheres)
{
    const double L = 12 * d;
    std::vector<Vector3> x;
    for (int i = 0; i < 12; ++i)
        for (int j = 0; j < 12; ++j)
            for (int k = 0; k < 12; ++k) x.emplace_back((i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d);
    const ParticleSet<3> water = waterLattice<3>(Vector3::Zero(), Vector3::Constant(L));
    const ParticleSet<3> grains = grainSet<3>(x);
    const std::vector<double> eps = porosity<3>(water, grains);
    const double exact = 1 - M_PI / 6;
    checkAgainstPack<3>("simple cubic pack", water, grains, eps, L, exact);
}

TEST(GrainPorosity, ClearWaterAndTheFloor)
{
    const ParticleSet<2> water = waterLattice<2>(Vector2(0, 0), Vector2(0.03, 0.03));
    for (double e : porosity<2>(water, grainSet<2>({}))) ASSERT_EQ(e, 1.0);
    // Grains stacked onto one spot: the water there reaches the floor 0.1 exactly, none below it.
    const std::vector<Vector2> heap(200, Vector2(0.015, 0.015));
    const std::vector<double> eps = porosity<2>(water, grainSet<2>(heap));
    EXPECT_EQ(*std::min_element(eps.begin(), eps.end()), 0.1);
}

// During a run the water carries eps rho V (its masses scaled when the pores were filled) and
// eps = w / (w + s) depends on positions and masses only. On the filled lattice it must give back
// the lattice's porosity in the bed's interior (bound 1%: the two forms agree where the kernel is
// full, w + s = 1 to the lattice sum's accuracy), and computing it again must change nothing
// (no iteration between steps: the form that divided by the last step's mixture volumes
// flipped between steps and diverged below eps = 0.5).
TEST(GrainPorosity, RunningFormKeepsTheFilledPorosity)
{
    const double L = 0.1;
    ParticleSet<2> water = waterLattice<2>(Vector2(0, 0), Vector2(L, L));
    const ParticleSet<2> grains = grainSet<2>(hexagonalPack(L, L));
    GrainPorosity<2> model(3 * d, 0.1);
    std::vector<double> lattice;
    model.fromLattice(water, grains, rho, lattice);
    auto& m = water.field<scalar>("mass");
    for (std::size_t a = 0; a < water.size(); ++a) m[a] *= lattice[a];
    std::vector<double> first, second;
    model.compute(water, grains, rho, first);
    model.compute(water, grains, rho, second);
    double worst = 0;
    for (std::size_t a = 0; a < water.size(); ++a)
    {
        ASSERT_EQ(first[a], second[a]);
        const Vector2& x = water.position()[a];
        if (x.minCoeff() > 3 * d && x.maxCoeff() < L - 3 * d) worst = std::max(worst, std::abs(first[a] / lattice[a] - 1));
    }
    std::cout << "running form against the lattice form, interior: worst " << 100 * worst << "%\n";
    EXPECT_LT(worst, 0.01);
}

// d eps/dt from the grains' velocities is minus the rate of the solid volume in the kernel over
// the mixture's, -(ds/dt)/(w + s): the continuity it enters lets the water give way to the grains
// (the water's own sum w, held here, is what the flow then changes). With eps = w/(w + s) and w
// fixed, s/(w + s) = (1/eps - 1) eps, so the rate must equal -eps d(1/eps)/dt, taken as a central
// difference with the grains moved by +-v dt (v differing per grain, dt = 1e-6 s: truncation
// ~1e-10 of the rate): agreement to 1e-5 of the largest rate.
TEST(GrainPorosity, RateMatchesTheMovingGrains)
{
    const double L = 0.05;
    ParticleSet<2> water = waterLattice<2>(Vector2(0, 0), Vector2(L, L));
    std::vector<Vector2> x = hexagonalPack(L, 0.5 * L);
    ParticleSet<2> grains = grainSet<2>(x);
    auto& v = grains.addField<Vector2>("U");
    for (std::size_t i = 0; i < x.size(); ++i) v[i] = Vector2(0.3 * std::sin(40 * x[i].y()), -0.2 + 0.1 * std::cos(60 * x[i].x()));
    auto& m = water.field<scalar>("mass");
    for (auto& mi : m) mi *= 0.7;  // water filling pores of any porosity
    GrainPorosity<2> model(3 * d, 0.01);
    std::vector<double> eps, rate, plus, minus;
    model.compute(water, grains, rho, eps, &rate);
    const double dt = 1e-6;
    for (std::size_t i = 0; i < x.size(); ++i) grains.position()[i] = x[i] + dt * v[i];
    model.compute(water, grains, rho, plus);
    for (std::size_t i = 0; i < x.size(); ++i) grains.position()[i] = x[i] - dt * v[i];
    model.compute(water, grains, rho, minus);
    double largest = 0, worst = 0;
    for (std::size_t a = 0; a < water.size(); ++a)
    {
        largest = std::max(largest, std::abs(rate[a]));
        worst = std::max(worst, std::abs(rate[a] + eps[a] * (1 / plus[a] - 1 / minus[a]) / (2 * dt)));
    }
    std::cout << "d eps/dt: largest " << largest << " 1/s, worst difference " << worst << " 1/s\n";
    EXPECT_GT(largest, 1.0);
    EXPECT_LT(worst, 1e-5 * largest);
}
