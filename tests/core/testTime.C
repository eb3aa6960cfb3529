// Time: OpenFOAM's meaning of startFrom, stopAt, writeControl, adjustable time steps, purgeWrite
// and run-time modification of controlDict.

#include "error/FatalError.H"
#include "time/Time.H"
#include "testHelpers.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <thread>
#include <unistd.h>

using namespace sphdem;
using sphdem::test::errorOf;
namespace fs = std::filesystem;

namespace
{

fs::path makeCase(const std::string& name, const std::string& controlDict)
{
    const fs::path dir = sphdem::test::scratchDirectory("time_" + name);
    fs::create_directories(dir / "system");
    std::ofstream(dir / "system" / "controlDict") << controlDict;
    return dir;
}

// Runs the loop with a fixed proposed step and returns the write times.
std::vector<double> writeTimes(Time& time, double proposed = 0)
{
    std::vector<double> writes;
    while (time.loop())
    {
        if (proposed > 0) time.setDeltaT(proposed);
        if (time.writeTime())
        {
            writes.push_back(time.value());
            fs::create_directories(time.timePath());
            time.recordWrite(time.timeName());
        }
    }
    return writes;
}

// A user's edit of controlDict during the run (the file time must change, so after a pause).
void editControlDict(const fs::path& dir, const std::string& text)
{
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::ofstream(dir / "system" / "controlDict") << text;
}

}  // namespace

TEST(Time, startFrom)
{
    const fs::path dir = makeCase("start", "startFrom latestTime; startTime 0; endTime 1; deltaT 0.1; writeInterval 1;");
    for (const char* t : {"0", "0.5", "0.25", "notATime"}) fs::create_directories(dir / t);
    EXPECT_DOUBLE_EQ(Time(dir).value(), 0.5);
    std::ofstream(dir / "system" / "controlDict") << "startFrom firstTime; endTime 1; deltaT 0.1; writeInterval 1;";
    EXPECT_DOUBLE_EQ(Time(dir).value(), 0.0);
    std::ofstream(dir / "system" / "controlDict") << "startFrom startTime; startTime 0.25; endTime 1; deltaT 0.1; writeInterval 1;";
    EXPECT_DOUBLE_EQ(Time(dir).value(), 0.25);
    fs::remove_all(dir);
}

TEST(Time, writeControlTimeStep)
{
    const fs::path dir = makeCase("timeStep", "startFrom startTime; startTime 0; endTime 1; deltaT 0.01; writeControl timeStep; writeInterval 25;");
    Time time(dir);
    const auto writes = writeTimes(time);
    ASSERT_EQ(writes.size(), 4u);
    // 1e-12: accumulated round-off of 100 additions of 0.01.
    EXPECT_NEAR(writes[0], 0.25, 1e-12);
    EXPECT_NEAR(writes.back(), 1.0, 1e-12);
    EXPECT_EQ(time.timeIndex(), 100);
    fs::remove_all(dir);
}

TEST(Time, writeControlRunTimeWritesOnCrossingAndAtTheEnd)
{
    const fs::path dir = makeCase("runTime", "startFrom startTime; startTime 0; endTime 0.5; deltaT 0.03; writeControl runTime; writeInterval 0.1;");
    Time time(dir);
    const auto writes = writeTimes(time);
    // Steps of 0.03 pass 0.1 at 0.09 (within half a step) or 0.12 ... OpenFOAM's rule: round to the nearest step.
    ASSERT_GE(writes.size(), 5u);
    for (std::size_t i = 0; i + 1 < writes.size(); ++i)
        EXPECT_NEAR(writes[i], 0.1 * double(i + 1), 0.5 * 0.03 + 1e-12) << i;
    // The run ends exactly at endTime and writes there.
    EXPECT_NEAR(writes.back(), 0.5, 1e-12);
    fs::remove_all(dir);
}

TEST(Time, adjustableRunTimeLandsOnWriteTimes)
{
    const fs::path dir = makeCase("adjustable", "startFrom startTime; startTime 0; endTime 0.3; deltaT 1e-3; adjustTimeStep yes; maxDeltaT 0.007;"
                                                " writeControl adjustableRunTime; writeInterval 0.05;");
    Time time(dir);
    const auto writes = writeTimes(time, 0.013);  // a step that does not divide the interval
    ASSERT_EQ(writes.size(), 6u);
    for (std::size_t i = 0; i < writes.size(); ++i)
        EXPECT_NEAR(writes[i], 0.05 * double(i + 1), 1e-12) << "write " << i;  // hit exactly, up to round-off
    // maxDeltaT caps the proposed 0.013; steps never exceed it.
    EXPECT_LE(time.deltaT(), 0.007 + 1e-15);
    fs::remove_all(dir);
}

// A run stopped at any step (SIGTERM writes that time) and continued from it must take the
// uninterrupted run's steps and write at its times, bit for bit, for every write control and for
// fixed steps cut by the stability limit: write times count from t = 0, and uniform/time holds the
// step taken and the next one. The solver's proposals depend on the step's index only, as a
// restart reproduces them.
namespace
{
double proposal(long index) { return index % 7 == 3 ? 0.004 : 0.013; }  // a limit that cuts some steps

// (time, index) of every write of a run, stopped after step `stopAt` (0: never), from `dir`'s latest time.
std::vector<std::pair<double, long>> writesOf(const fs::path& dir, long stopAt = 0)
{
    std::vector<std::pair<double, long>> writes;
    Time time(dir);
    while (time.loop())
    {
        if (time.timeIndex() == stopAt) time.writeAndStop();
        time.setDeltaT(proposal(time.timeIndex()));  // the solver picks the next step before the write
        if (time.writeTime())
        {
            writes.emplace_back(time.value(), time.timeIndex());
            fs::create_directories(time.timePath() / "uniform");
            time.writeState(time.timePath());
        }
    }
    return writes;
}
}  // namespace

TEST(Time, aRunContinuedFromAnyStepWritesAtTheUninterruptedTimes)
{
    for (const std::string control : {"writeControl adjustableRunTime; writeInterval 0.05; adjustTimeStep yes;",
                                      "writeControl runTime; writeInterval 0.05; adjustTimeStep yes;",
                                      // (growing steps that end just short of a write time: the write
                                      // index must come from the step taken, not the next one)
                                      "writeControl runTime; writeInterval 0.0107; adjustTimeStep yes;",
                                      "writeControl timeStep; writeInterval 4; adjustTimeStep yes;",
                                      // (a fixed step the limit cuts every seventh step)
                                      "writeControl runTime; writeInterval 0.05; adjustTimeStep no; deltaT 0.006;"})
    {
        const std::string settings = "startFrom latestTime; startTime 0; endTime 0.3; deltaT 1e-3; maxDeltaT 0.007; " + control;
        const fs::path whole = makeCase("whole", settings);
        const auto expected = writesOf(whole);
        fs::remove_all(whole);
        ASSERT_GT(expected.size(), 4u) << control;
        for (long stop = 1; stop < expected.back().second; ++stop)
        {
            const fs::path parts = makeCase("parts", settings);
            auto writes = writesOf(parts, stop);
            ASSERT_EQ(writes.back().second, stop) << control;
            // The signal's own time, unless the run wrote there anyway.
            if (std::find(expected.begin(), expected.end(), writes.back()) == expected.end()) writes.pop_back();
            const auto rest = writesOf(parts);
            writes.insert(writes.end(), rest.begin(), rest.end());
            // Exact: a continued run is the same arithmetic on the same doubles.
            EXPECT_EQ(writes, expected) << control << " stopped after step " << stop;
            fs::remove_all(parts);
        }
    }
}

TEST(Time, deltaTGrowsAtMostTwentyPercentPerStep)
{
    const fs::path dir = makeCase("growth", "startFrom startTime; startTime 0; endTime 1; deltaT 1e-4; adjustTimeStep yes; writeControl runTime; writeInterval 1;");
    Time time(dir);
    ASSERT_TRUE(time.loop());
    time.setDeltaT(1.0);
    EXPECT_NEAR(time.deltaT(), 1.2e-4, 1e-18);
    fs::remove_all(dir);
}

// Which limit chose the step, as the log says it: the stable step trimmed to land on a write
// time still chose it, and so did the growth back towards the step taken before such a trim;
// the growth beyond it and maxDeltaT did not. (Before, every step of a run writing at
// adjustable run times was reported as limited by controlDict.)
TEST(Time, whatChoseTheStep)
{
    const fs::path dir = makeCase("chose", "startFrom startTime; startTime 0; endTime 1; deltaT 0.04; adjustTimeStep yes; writeControl adjustableRunTime; writeInterval 0.1;");
    {
        Time time(dir);
        ASSERT_TRUE(time.loop());  // t = 0.04
        EXPECT_TRUE(time.setDeltaT(0.04));
        EXPECT_NEAR(time.deltaT(), 0.03, 1e-15);  // 0.06 to the write: 2 steps instead of 1.5
        ASSERT_TRUE(time.loop());                  // t = 0.07
        EXPECT_TRUE(time.setDeltaT(0.04));         // 1.2 x 0.03 = 0.036 < 0.04: growing back
        EXPECT_NEAR(time.deltaT(), 0.03, 1e-15);
        ASSERT_TRUE(time.loop());                  // t = 0.1, the write
        EXPECT_TRUE(time.setDeltaT(0.1));          // 0.036, as before the trim
        EXPECT_NEAR(time.deltaT(), 0.1 / 3, 1e-15);
        ASSERT_TRUE(time.loop());
        EXPECT_FALSE(time.setDeltaT(0.1));         // 0.04, beyond the 0.036 before the trim: growth
    }
    std::ofstream(dir / "system" / "controlDict") << "startFrom startTime; startTime 0; endTime 1; deltaT 0.04; adjustTimeStep yes; maxDeltaT 0.025; writeControl adjustableRunTime; writeInterval 0.1;";
    Time time(dir);
    ASSERT_TRUE(time.loop());
    EXPECT_FALSE(time.setDeltaT(0.03));  // 0.025: maxDeltaT
    fs::remove_all(dir);
}

TEST(Time, purgeWriteKeepsTheLatest)
{
    const fs::path dir = makeCase("purge", "startFrom startTime; startTime 0; endTime 1; deltaT 0.1; writeControl timeStep; writeInterval 1; purgeWrite 3;");
    Time time(dir);
    writeTimes(time);
    const auto times = Time::timeDirectories(dir);
    ASSERT_EQ(times.size(), 3u);
    EXPECT_EQ(times.back().second, "1");
    EXPECT_EQ(times.front().second, "0.8");
    fs::remove_all(dir);
}

TEST(Time, stopAtWriteNowThroughRunTimeModification)
{
    const fs::path dir = makeCase("modify", "startFrom startTime; startTime 0; endTime 100; deltaT 1; writeControl timeStep; writeInterval 1000;");
    Time time(dir);
    std::vector<double> writes;
    while (time.loop())
    {
        if (time.timeIndex() == 3)
        {
            editControlDict(dir, "startFrom startTime; startTime 0; endTime 100; deltaT 1; writeControl timeStep; writeInterval 1000; stopAt writeNow;");
        }
        if (time.writeTime()) writes.push_back(time.value());
    }
    // Re-read before step 4, which then writes and stops.
    EXPECT_EQ(time.timeIndex(), 4);
    ASSERT_EQ(writes.size(), 1u);
    EXPECT_DOUBLE_EQ(writes[0], 4);
    fs::remove_all(dir);
}

// Which writes are on the schedule: those of writeControl and the run's last step are, a write
// asked for by a stop (a signal, stopAt writeNow) between them is not (the pressure solver then
// writes what it keeps, since the uninterrupted run has no write there).
TEST(Time, aStopsWriteIsNotScheduled)
{
    const fs::path dir = makeCase("scheduled", "startFrom startTime; startTime 0; endTime 1; deltaT 0.1; writeControl timeStep; writeInterval 4;");
    // (step, scheduled) of each write of a run stopped after step `stopAt` (0: never).
    const auto writes = [&](long stopAt) {
        std::vector<std::pair<long, bool>> w;
        Time time(dir);
        while (time.loop())
        {
            if (time.timeIndex() == stopAt) time.writeAndStop();
            if (time.writeTime()) w.emplace_back(time.timeIndex(), time.scheduledWrite());
        }
        return w;
    };
    using W = std::vector<std::pair<long, bool>>;
    EXPECT_EQ(writes(0), (W{{4, true}, {8, true}, {10, true}}));  // the last step writes on the schedule
    EXPECT_EQ(writes(6), (W{{4, true}, {6, false}}));
    EXPECT_EQ(writes(8), (W{{4, true}, {8, true}}));  // a stop on a scheduled write leaves it scheduled
    fs::remove_all(dir);
    // A clockTime write depends on the machine's speed: not scheduled (only the end is).
    const fs::path clock = makeCase("scheduledClock", "startFrom startTime; startTime 0; endTime 1; deltaT 0.25; writeControl clockTime; writeInterval 1e-9;");
    Time time(clock);
    std::vector<std::pair<long, bool>> w;
    while (time.loop())
    {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));  // (the clock moves on between steps)
        if (time.writeTime()) w.emplace_back(time.timeIndex(), time.scheduledWrite());
    }
    ASSERT_FALSE(w.empty());
    EXPECT_EQ(w.back(), (std::pair<long, bool>{4, true}));
    for (std::size_t k = 0; k + 1 < w.size(); ++k) EXPECT_FALSE(w[k].second) << "step " << w[k].first;
    fs::remove_all(clock);
}

TEST(Time, aBrokenEditDuringARunKeepsTheOldSettings)
{
    const fs::path dir = makeCase("brokenEdit", "startFrom startTime; startTime 0; endTime 5; deltaT 1; writeInterval 1;");
    Time time(dir);
    ASSERT_TRUE(time.loop());
    editControlDict(dir, "endTime oops; deltaT 1; writeInterval 1;");
    int steps = 1;
    while (time.loop()) ++steps;
    EXPECT_EQ(steps, 5);
    fs::remove_all(dir);
}

// An edit that fails after some settings have been read must leave none of them changed: here
// writeControl timeStep was taken before its writeInterval 0.5 was refused, and the next step's
// "index % 0" stopped the run with SIGFPE.
TEST(Time, anEditRefusedHalfWayChangesNothing)
{
    const fs::path dir = makeCase("halfEdit", "startFrom startTime; startTime 0; endTime 1; deltaT 0.1; writeControl runTime; writeInterval 0.2;");
    Time time(dir);
    ASSERT_TRUE(time.loop());
    editControlDict(dir, "startFrom startTime; startTime 0; endTime 1; deltaT 0.1; writeControl timeStep; writeInterval 0.5;");
    const auto writes = writeTimes(time);
    EXPECT_EQ(time.writeControl(), Time::WriteControl::runTime);
    ASSERT_EQ(writes.size(), 5u);  // 0.2 ... 1.0, as before the edit
    EXPECT_NEAR(writes.front(), 0.2, 1e-12);
    fs::remove_all(dir);
}

TEST(Time, timeNames)
{
    const fs::path dir = makeCase("names", "startFrom startTime; startTime 0; endTime 1; deltaT 0.1; writeInterval 1;");
    const Time time(dir);
    EXPECT_EQ(time.timeName(0.0), "0");
    EXPECT_EQ(time.timeName(0.1), "0.1");
    EXPECT_EQ(time.timeName(1e-5), "1e-05");
    EXPECT_EQ(time.timeName(0.30000000000000004), "0.3");
    fs::remove_all(dir);
}

TEST(Time, badSettingsAreClearErrors)
{
    const fs::path dir = makeCase("bad", "startFrom startTime; startTime 0; endTime 1; deltaT 0.1; writeControl runtime; writeInterval 1;");
    std::string e = errorOf([&] { Time t(dir); });
    EXPECT_NE(e.find("controlDict:1: entry 'writeControl': Unknown writeControl type 'runtime' (did you mean 'runTime'?)"), std::string::npos) << e;
    EXPECT_NE(e.find("(timeStep runTime adjustableRunTime adjustable clockTime cpuTime)"), std::string::npos) << e;
    std::ofstream(dir / "system" / "controlDict") << "startFrom startTime; startTime 0; endTime 1;\ndeltaT -0.1; writeInterval 1;";
    e = errorOf([&] { Time t(dir); });
    EXPECT_NE(e.find("controlDict:2: entry 'deltaT': expected a time step > 0, found -0.1"), std::string::npos) << e;
    std::ofstream(dir / "system" / "controlDict") << "startFrom startTime; startTime 2; endTime 1; deltaT 0.1; writeInterval 1;";
    e = errorOf([&] { Time t(dir); });
    EXPECT_NE(e.find("expected endTime >= start time 2"), std::string::npos) << e;
    fs::remove(dir / "system" / "controlDict");
    e = errorOf([&] { Time t(dir); });
    EXPECT_NE(e.find("controlDict: file not found"), std::string::npos) << e;
    fs::remove_all(dir);
}
