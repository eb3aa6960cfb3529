// The energy guard's rule on energy histories like those measured (src/isph/projection/EnergyGuard.H):
// decay, an impact's one-step overshoot and a jump that decays pass; a climb stops the run.

#include "projection/EnergyGuard.H"

#include <gtest/gtest.h>

#include <vector>

using namespace sphdem;

namespace
{
// Feeds the history (one value a step of 1 ms) to a guard with the scale 100 J; returns the step
// that threw, or -1.
int stopsAt(const std::vector<double>& energies)
{
    EnergyGuard guard(energies.front(), 100.0);
    for (std::size_t k = 0; k < energies.size(); ++k)
    {
        try
        {
            guard.check(energies[k], 1e-3 * double(k), [] { return "fastest: nowhere"; });
        }
        catch (const FatalError&)
        {
            return int(k);
        }
    }
    return -1;
}
}  // namespace

TEST(EnergyGuard, PassesDecayOvershootAndADecayingJump)
{
    EXPECT_EQ(stopsAt({100, 90, 80, 70, 60, 50}), -1);
    // A column thrown flat at a wall: the energy doubles for one step, then is lost.
    EXPECT_EQ(stopsAt({100, 95, 90, 190, 60, 40, 30}), -1);
    // The jet a wall impact throws: +15 J in one step, then decay.
    EXPECT_EQ(stopsAt({100, 50, 20, 35, 34, 33, 32, 31, 30}), -1);
    // Fluctuations within 3 J of the lowest.
    EXPECT_EQ(stopsAt({100, 98, 99, 97.5, 99.9, 98, 100.4, 99}), -1);
}

TEST(EnergyGuard, StopsAClimbAtItsSecondHigh)
{
    // The dry low-porosity bed: a sawtooth climbing away from 57.5 J (3% of 100 J is 3 J).
    EXPECT_EQ(stopsAt({60, 57.5, 58, 57.6, 58.5, 58.2, 60.6, 60.4, 61.0, 60.9, 63}), 10);  // 60.4 is back within 3 J
    try
    {
        EnergyGuard guard(10, 10);
        for (double e : {10.0, 11.0, 12.0}) guard.check(e, 0.5, [] { return "fastest: particle id 7"; });
        FAIL() << "no stop";
    }
    catch (const FatalError& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("rose by 2 J since t = 0 s (20% of the 10 J"), std::string::npos) << m;
        EXPECT_NE(m.find("still climbing at t = 0.5 s: the flow is unstable (fastest: particle id 7)"), std::string::npos) << m;
    }
}
