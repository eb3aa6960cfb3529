#pragma once
// Simulation time driven by system/controlDict with OpenFOAM's meaning of every entry:
// startFrom, startTime, stopAt, endTime, deltaT, adjustTimeStep, maxCo, maxDeltaT, writeControl,
// writeInterval, purgeWrite, writeFormat, writePrecision, timePrecision, runTimeModifiable.

#include "dictionary/Dictionary.H"

#include <chrono>
#include <ctime>
#include <deque>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

namespace sphdem
{

class Time
{
public:
    enum class StartFrom { firstTime, startTime, latestTime };
    enum class StopAt { endTime, writeNow, noWriteNow, nextWrite };
    enum class WriteControl { timeStep, runTime, adjustableRunTime, clockTime, cpuTime };
    enum class WriteFormat { ascii, binary };

    // Reads <caseDir>/system/controlDict and sets the start time (from startFrom). The time
    // directories are in `timesDir`: the case itself, or a process's processor<N> of a run in parallel.
    explicit Time(const std::filesystem::path& caseDir, const std::filesystem::path& timesDir = {});

    // ---- state ----
    double value() const { return value_; }
    double deltaT() const { return deltaT_; }
    double deltaT0() const { return deltaT0_; }
    long timeIndex() const { return timeIndex_; }
    double startTime() const { return startTime_; }
    double endTime() const { return endTime_; }
    std::string timeName() const { return timeName(value_); }
    std::string timeName(double t) const;
    std::filesystem::path caseDir() const { return caseDir_; }
    std::filesystem::path timePath() const { return timesDir_ / timeName(); }
    const std::filesystem::path& timesDir() const { return timesDir_; }
    const Dictionary& controlDict() const { return controlDict_; }

    // ---- settings ----
    bool adjustTimeStep() const { return adjustTimeStep_; }
    double maxCo() const { return maxCo_; }
    double maxDeltaT() const { return maxDeltaT_; }
    // Wall seconds between the log's progress lines (RunProgress).
    double progressInterval() const { return progressInterval_; }
    WriteFormat writeFormat() const { return writeFormat_; }
    int writePrecision() const { return writePrecision_; }
    WriteControl writeControl() const { return writeControl_; }
    double writeInterval() const { return writeInterval_; }

    // ---- stepping (OpenFOAM style: while (time.loop()) { ... if (time.writeTime()) write; }) ----
    // Re-reads a modified controlDict, advances one step and returns false once the run is over.
    bool loop();
    // Is there a step left to take?
    bool running() const;
    // Advances by deltaT and decides whether this step writes.
    void advance();
    bool writeTime() const { return writeTime_; }
    // Whether this step writes by writeControl's steps or simulated times (or as the run's last
    // step), not only because a stop was asked for (a signal, stopAt writeNow) or the wall clock
    // came round (clockTime, cpuTime): a run continued from a scheduled write meets that write
    // in the uninterrupted run too, one continued from the others does not.
    bool scheduledWrite() const { return scheduledWrite_; }
    // Asks for a write at the end of this step (e.g. on SIGTERM), then stop.
    void writeAndStop();

    // Proposes the stable step; with adjustTimeStep it is limited by maxDeltaT and a growth of
    // 1.2 per step, and trimmed to land on write times (adjustableRunTime) and on endTime; without,
    // the step is controlDict's deltaT or the stable step if that is smaller. Returns whether
    // the stable step chose it: the trimming to write times and endTime shortens the step only
    // to spread the same interval evenly, so it does not count (maxDeltaT and the growth do).
    bool setDeltaT(double stableDeltaT);

    // <timeDir>/uniform/time: value, index and the current and previous steps, read back on
    // restart so that a continued run takes exactly the steps an uninterrupted one would.
    void writeState(const std::filesystem::path& timeDir) const;

    // Records a completed write; applies purgeWrite (removes the oldest time directories).
    void recordWrite(const std::string& timeName);

    // ---- log ----
    double elapsedClockTime() const;
    double elapsedCpuTime() const;
    // "ExecutionTime = 1.23 s  ClockTime = 2 s"
    void printExecutionTime(std::ostream& os) const;

    // Numeric time directories of the case, sorted.
    static std::vector<std::pair<double, std::string>> timeDirectories(const std::filesystem::path& caseDir);

    // Re-reads the controlDict if it changed on disk (runTimeModifiable); returns whether it did.
    bool readIfModified();

    // A run in parallel: what each process would decide from the disk or its own clock (an
    // edited controlDict, a write by clockTime or cpuTime) is the master's decision, `decide(mine)`
    // on every process, so that all take the same steps and write the same times.
    void setMasterDecides(std::function<bool(bool)> decide) { masterDecides_ = std::move(decide); }

private:
    void readSettings(const Dictionary& dict);
    void adjustToWriteTimes();
    void resetWriteIndex();
    void refuseEndlessFixedStep() const;
    // The number of runTime write intervals from t = 0 to this time (within half the step taken).
    long runTimeWriteIndex(double stepTaken) const;

    std::filesystem::path caseDir_;
    std::filesystem::path timesDir_;
    std::filesystem::path controlDictPath_;
    Dictionary controlDict_;
    std::filesystem::file_time_type controlDictTime_;

    StartFrom startFrom_ = StartFrom::latestTime;
    StopAt stopAt_ = StopAt::endTime;
    WriteControl writeControl_ = WriteControl::timeStep;
    WriteFormat writeFormat_ = WriteFormat::ascii;
    double startTime_ = 0, endTime_ = 0, deltaT_ = 0, deltaT0_ = 0, maxCo_ = 0.2, maxDeltaT_ = 0, progressInterval_ = 5;
    // controlDict's deltaT, and the last stable step the solver proposed: a fixed step is the
    // smaller of the two at every step.
    double requestedDeltaT_ = 0, lastStableDeltaT_ = std::numeric_limits<double>::max();
    double writeInterval_ = 1;
    bool adjustTimeStep_ = false, runTimeModifiable_ = true;
    int writePrecision_ = 6, timePrecision_ = 6, purgeWrite_ = 0;

    double value_ = 0;
    long timeIndex_ = 0;
    long writeTimeIndex_ = 0;
    bool writeTime_ = false, scheduledWrite_ = false, stopRequested_ = false;
    double untrimmedDeltaT_ = 0;  // the last step before its trim to a write time or endTime
    std::deque<std::string> writtenTimes_;
    std::function<bool(bool)> masterDecides_;

    std::chrono::steady_clock::time_point clockStart_;
    std::clock_t cpuStart_;
};

}  // namespace sphdem
