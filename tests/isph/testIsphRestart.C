// What a restarted ISPH run takes from the files: the smoothing length must be the first run's
// even when the water's masses no longer give the lattice volume back (the grains' porosity has
// changed under water whose mass eps rho V0 was set where it was made).

#include "io/NativeFieldIO.H"
#include "projection/IsphSolver.H"
#include "PeriodicWater.H"
#include "testHelpers.H"

#include <gtest/gtest.h>

using namespace sphdem;
using namespace sphdem::test;

TEST(IsphRestart, TheSpacingIsTheFirstRunsWhateverThePorosityDoes)
{
    const double dx = 1e-3, rho = 1000;
    const int n = 10;
    ParticleSet<2> water = periodicWater(n, dx, rho);
    auto& eps = water.addField<scalar>("porosity", 1.0);
    auto& m = water.field<scalar>("mass");
    // Six in ten particles inside a bed at porosity 0.5 (masses eps rho V0): V = m / (eps rho) = V0 for all.
    for (std::size_t i = 0; i < water.size(); ++i)
        if (i % 10 < 6) eps[i] = 0.5, m[i] *= 0.5;
    PhaseTimers timers;
    const double first = IsphSolver<2>(water, nullptr, periodicSettings(n, dx, rho, 1e-6, Vector2::Zero()), tightPcg(), timers).spacing();
    EXPECT_NEAR(first, dx, 1e-15);
    // The bed loosens to 0.7 before the write: m / (eps rho) is now 0.71 V0 for most particles.
    for (std::size_t i = 0; i < water.size(); ++i)
        if (eps[i] < 1) eps[i] = 0.7;
    const std::filesystem::path dir = scratchDirectory("isphRestart");
    writeParticleSet(water, dir / "water", "0.1/water", StreamFormat::binary);
    ParticleSet<2> restarted = readParticleSet<2>(dir / "water", "water");
    const double again = IsphSolver<2>(restarted, nullptr, periodicSettings(n, dx, rho, 1e-6, Vector2::Zero()), tightPcg(), timers).spacing();
    EXPECT_EQ(again, first);  // bit for bit: the smoothing length sets every kernel value
    std::filesystem::remove_all(dir);
}
