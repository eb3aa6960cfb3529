// The progress line: when it is printed, what it says, and the ETA's arithmetic, on a run whose
// wall clock the test drives.

#include "time/RunProgress.H"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using namespace sphdem;

TEST(RunProgress, OneLinePerIntervalOfWallTime)
{
    // A run from t = 0 to 1 s at 0.001 s per step and 0.01 s of wall time per step: 10 s in all.
    RunProgress progress(2.0, 0, 0, 100.0);
    std::ostringstream os;
    for (long step = 1; step <= 1000; ++step) progress.update(os, 0.001 * step, 1, step, 100.0 + 0.01 * step);
    std::size_t lines = 0;
    for (char c : os.str()) lines += c == '\n';
    // Every 2 s of the 10 s: at 2, 4, 6, 8 and 10 s, not once a step.
    EXPECT_EQ(lines, 5u) << os.str();
    EXPECT_NE(os.str().find("Progress: t = 0.2 of 1 s (20.0%), step 200, 100 steps/s, clock 2.0 s, ETA 8.0 s\n"),
              std::string::npos)
        << os.str();
}

TEST(RunProgress, EtaIsTheTimeLeftAtTheMeanRateSinceTheStart)
{
    // Started at t = 0.5 s (a restart), step 400, wall 10 s.
    RunProgress progress(0, 0.5, 400, 10.0);
    // 0.1 s simulated in 20 s of wall time: 0.4 s left takes 80 s more.
    EXPECT_DOUBLE_EQ(progress.remaining(0.6, 1.0, 30.0), 80.0);
    EXPECT_DOUBLE_EQ(progress.remaining(1.0, 1.0, 30.0), 0.0);
    // Before simulated time has moved there is no rate to go by.
    EXPECT_TRUE(std::isinf(progress.remaining(0.5, 1.0, 11.0)));
    std::ostringstream os;
    progress.finish(os, 1.0, 1.0, 2400, 410.0);
    EXPECT_EQ(os.str(), "Progress: t = 1 of 1 s (100%), 2000 steps in 6m40s (5 steps/s)\n");
}

TEST(RunProgress, DurationsReadAsAPersonWrites)
{
    EXPECT_EQ(formatDuration(3.14), "3.1 s");
    EXPECT_EQ(formatDuration(42.4), "42 s");
    EXPECT_EQ(formatDuration(192), "3m12s");
    EXPECT_EQ(formatDuration(3900), "1h05m");
    EXPECT_EQ(formatDuration(-1), "0.0 s");
}
