#pragma once
// The progress line of a run, every few seconds of wall time and once at the end, so that a long
// run's log says how far it is and when it will end without flooding the file:
//   Progress: t = 0.25 of 1 s (25.0%), step 812, 14.3 steps/s, clock 57 s, ETA 2m51s
//   Progress: t = 1 of 1 s (100%), 3049 steps in 26 s (117 steps/s)
// The ETA is the simulated time left at the mean rate of simulated time per wall second since
// the run's first step: steadier than the last interval's rate, whose steps may be of a splash.
// The wall times are given by the caller (seconds from any origin), so that tests can drive it.

#include <iosfwd>
#include <string>

namespace sphdem
{

class RunProgress
{
public:
    // interval: wall seconds between lines (0: a line after every step); the run starts at
    // simulated time startTime, step startIndex, wall time wallStart.
    RunProgress(double interval, double startTime, long startIndex, double wallStart);

    // After a step: a line once `interval` has passed since the last one.
    void update(std::ostream& os, double time, double endTime, long timeIndex, double wall);
    // At the end of the run: the steps and rate of the whole run.
    void finish(std::ostream& os, double time, double endTime, long timeIndex, double wall) const;

    // Estimated wall seconds to endTime (infinite before simulated time has advanced).
    double remaining(double time, double endTime, double wall) const;

    void setInterval(double interval) { interval_ = interval; }

private:
    double interval_, startTime_, wallStart_, lastLine_;
    long startIndex_;
};

// "42 s", "3m12s", "1h05m": a duration as a person reads it.
std::string formatDuration(double seconds);

}  // namespace sphdem
