#include "Time.H"
#include "error/FatalError.H"
#include "runTimeSelection/RunTimeSelection.H"
#include "primitives/NumberText.H"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

namespace sphdem
{

namespace fs = std::filesystem;

namespace
{
const auto positive = [](double v) { return v > 0; };
}

Time::Time(const fs::path& caseDir, const fs::path& timesDir)
    : caseDir_(caseDir), timesDir_(timesDir.empty() ? caseDir : timesDir), controlDictPath_(caseDir / "system" / "controlDict"),
      clockStart_(std::chrono::steady_clock::now()), cpuStart_(std::clock())
{
    controlDict_ = Dictionary::read(controlDictPath_);
    controlDictTime_ = fs::last_write_time(controlDictPath_);
    readSettings(controlDict_);

    startFrom_ = selectNamedOrDefault<StartFrom>(controlDict_, "startFrom",
        {{"firstTime", StartFrom::firstTime}, {"startTime", StartFrom::startTime}, {"latestTime", StartFrom::latestTime}},
        "startFrom", StartFrom::startTime);
    const auto times = timeDirectories(timesDir_);
    switch (startFrom_)
    {
        case StartFrom::startTime: startTime_ = controlDict_.get<double>("startTime"); break;
        case StartFrom::firstTime:
            if (times.empty()) throw FatalError(controlDictPath_.string(), 0, "startFrom firstTime: the case has no time directory");
            startTime_ = times.front().first;
            break;
        case StartFrom::latestTime:
            startTime_ = times.empty() ? controlDict_.getOrDefault<double>("startTime", 0.0) : times.back().first;
            break;
    }
    if (endTime_ < startTime_)
        throw FatalError(controlDictPath_.string(), controlDict_.find("endTime")->line,
                         "entry 'endTime': expected endTime >= start time " + timeName(startTime_) + ", found "
                             + timeName(endTime_));
    value_ = startTime_;
    deltaT0_ = deltaT_;
    const fs::path state = timesDir_ / timeName(startTime_) / "uniform" / "time";
    if (fs::exists(state))
    {
        const Dictionary d = Dictionary::read(state);
        timeIndex_ = long(d.get<label>("index"));
        value_ = d.get<double>("value");
        // The steps the run took on with; a fixed step also keeps what the stability limits
        // cut it to (a smaller deltaT in controlDict still applies).
        const double next = d.getChecked<double>("deltaT", positive, "a time step > 0");
        deltaT_ = adjustTimeStep_ ? next : std::min(requestedDeltaT_, next);
        deltaT0_ = d.getChecked<double>("deltaT0", positive, "a time step > 0");
    }
    else if (startTime_ > 0)
        // A time isphDem wrote holds it; without it the run can go on, but not step for step.
        warning(state.string() + " not found: the run starts at t = " + timeName(startTime_)
                + " with time index 0 and controlDict's deltaT, not with the step an uninterrupted run would take "
                  "(its results then differ from that run's in the last digits)");
    refuseEndlessFixedStep();
    resetWriteIndex();
}

void Time::refuseEndlessFixedStep() const
{
    // A fixed step that cannot reach endTime (1e-30 s: t + deltaT rounds back to t, or would take
    // 1e30 steps) would run for ever without a word.
    if (adjustTimeStep_) return;
    const double steps = (endTime_ - value_) / requestedDeltaT_;
    if (steps > 1e9 || value_ + requestedDeltaT_ == value_)
        throw FatalError(controlDictPath_.string(), controlDict_.find("deltaT")->line,
                         "entry 'deltaT': a fixed step of " + numberText(requestedDeltaT_) + " s would take " + numberText(steps)
                             + " steps from t = " + timeName(value_) + " to endTime " + timeName(endTime_)
                             + ": expected a step that reaches endTime in at most 1e9 steps (or adjustTimeStep yes)");
}

void Time::resetWriteIndex()
{
    // Write times count from t = 0 (and the time index from 0), not from the start of this run:
    // a run continued from any time it wrote, a SIGTERM's time too, then writes at the very times,
    // and lands its steps on them exactly as, the uninterrupted run.
    switch (writeControl_)
    {
        case WriteControl::timeStep: writeTimeIndex_ = 0; break;
        case WriteControl::runTime:
        case WriteControl::adjustableRunTime: writeTimeIndex_ = runTimeWriteIndex(deltaT0_); break;
        case WriteControl::clockTime: writeTimeIndex_ = long(std::floor(elapsedClockTime() / writeInterval_)); break;
        case WriteControl::cpuTime: writeTimeIndex_ = long(std::floor(elapsedCpuTime() / writeInterval_)); break;
    }
}

long Time::runTimeWriteIndex(double stepTaken) const
{
    return long(std::floor((value_ + 0.5 * stepTaken) / writeInterval_));
}

void Time::writeState(const fs::path& timeDir) const
{
    Dictionary d = Dictionary::withHeader("time");
    d.set("value", value_);
    d.set("name", timeName());
    d.set("index", label(timeIndex_));
    d.set("deltaT", deltaT_);
    d.set("deltaT0", deltaT0_);
    d.writeFile(timeDir / "uniform" / "time");
}

void Time::readSettings(const Dictionary& d)
{
    // OpenFOAM's entries that sphdem does not use (its cases carry them) are known too, so that
    // only misspellings are warned about.
    d.warnUnknownKeys({"FoamFile", "application", "startFrom", "startTime", "stopAt", "endTime", "deltaT", "adjustTimeStep",
                       "maxCo", "maxDeltaT", "writeControl", "writeInterval", "purgeWrite", "writeFormat", "writePrecision",
                       "writeCompression", "timeFormat", "timePrecision", "runTimeModifiable", "functions", "libs",
                       "graphFormat", "maxAlphaCo", "progressInterval", "DebugSwitches", "InfoSwitches", "OptimisationSwitches"});
    endTime_ = d.get<double>("endTime");
    deltaT_ = requestedDeltaT_ = d.getChecked<double>("deltaT", positive, "a time step > 0");
    writeControl_ = selectNamedOrDefault<WriteControl>(d, "writeControl",
        {{"timeStep", WriteControl::timeStep}, {"runTime", WriteControl::runTime},
         {"adjustableRunTime", WriteControl::adjustableRunTime}, {"adjustable", WriteControl::adjustableRunTime},
         {"clockTime", WriteControl::clockTime}, {"cpuTime", WriteControl::cpuTime}},
        "writeControl", WriteControl::timeStep);
    writeInterval_ = d.getChecked<double>("writeInterval", positive, "an interval > 0");
    if (writeControl_ == WriteControl::timeStep && writeInterval_ != std::floor(writeInterval_))
        throw FatalError(d.file(), d.find("writeInterval")->line,
                         "entry 'writeInterval': writeControl timeStep expects a whole number of steps");
    stopAt_ = selectNamedOrDefault<StopAt>(d, "stopAt",
        {{"endTime", StopAt::endTime}, {"writeNow", StopAt::writeNow}, {"noWriteNow", StopAt::noWriteNow},
         {"nextWrite", StopAt::nextWrite}},
        "stopAt", StopAt::endTime);
    writeFormat_ = selectNamedOrDefault<WriteFormat>(d, "writeFormat",
        {{"ascii", WriteFormat::ascii}, {"binary", WriteFormat::binary}}, "writeFormat", WriteFormat::ascii);
    adjustTimeStep_ = d.getOrDefault<bool>("adjustTimeStep", false);
    maxCo_ = d.getCheckedOrDefault<double>("maxCo", 0.2, positive, "a Courant number > 0");
    maxDeltaT_ = d.getCheckedOrDefault<double>("maxDeltaT", std::numeric_limits<double>::max(), positive,
                                               "a time step > 0");
    writePrecision_ = int(d.getCheckedOrDefault<label>("writePrecision", 6, [](label p) { return p > 0 && p <= 17; },
                                                       "a precision from 1 to 17"));
    timePrecision_ = int(d.getCheckedOrDefault<label>("timePrecision", 6, [](label p) { return p > 0 && p <= 17; },
                                                      "a precision from 1 to 17"));
    purgeWrite_ = int(d.getCheckedOrDefault<label>("purgeWrite", 0, [](label p) { return p >= 0; }, "a count >= 0"));
    runTimeModifiable_ = d.getOrDefault<bool>("runTimeModifiable", true);
    progressInterval_ = d.getCheckedOrDefault<double>("progressInterval", 5.0, [](double s) { return s >= 0; },
                                                      "wall seconds >= 0 between progress lines");
}

std::string Time::timeName(double t) const
{
    // OpenFOAM's general format with timePrecision digits; exact zero is "0".
    std::ostringstream os;
    os << std::setprecision(timePrecision_) << (std::abs(t) < 1e-300 ? 0.0 : t);
    return os.str();
}

std::vector<std::pair<double, std::string>> Time::timeDirectories(const fs::path& caseDir)
{
    std::vector<std::pair<double, std::string>> times;
    if (!fs::is_directory(caseDir)) return times;
    for (const auto& item : fs::directory_iterator(caseDir))
    {
        if (!item.is_directory()) continue;
        const std::string name = item.path().filename().string();
        double value = 0;
        const auto r = std::from_chars(name.data(), name.data() + name.size(), value);
        if (r.ec == std::errc() && r.ptr == name.data() + name.size()) times.emplace_back(value, name);
    }
    std::sort(times.begin(), times.end());
    return times;
}

bool Time::readIfModified()
{
    if (!runTimeModifiable_) return false;
    std::error_code ec;
    const auto stamp = fs::last_write_time(controlDictPath_, ec);
    bool modified = !ec && stamp != controlDictTime_;
    if (masterDecides_) modified = masterDecides_(modified);
    if (!modified) return false;
    controlDictTime_ = stamp;
    // A broken edit may fail half-way through the settings: all of them are then restored.
    const Time previous = *this;
    try
    {
        Dictionary fresh = Dictionary::read(controlDictPath_);
        const double oldDeltaT = deltaT_;
        readSettings(fresh);
        // The solver keeps control of an adjustable step; a fixed one takes the new deltaT within
        // the last stable step the solver proposed.
        deltaT_ = adjustTimeStep_ ? oldDeltaT : std::min(requestedDeltaT_, lastStableDeltaT_);
        resetWriteIndex();  // a new writeControl or writeInterval counts from now
        controlDict_ = std::move(fresh);
        std::cout << "Re-reading object controlDict from file " << controlDictPath_.string() << '\n';
        return true;
    }
    catch (const FatalError& e)
    {
        // A typo in a running case must not kill hours of work: keep the previous settings.
        *this = previous;
        controlDictTime_ = stamp;
        warning(std::string(e.what()) + "\n    keeping the previous controlDict settings");
        return false;
    }
}

bool Time::running() const
{
    // A millionth of a step absorbs the round-off of summing steps.
    return !stopRequested_ && value_ + 1e-6 * deltaT_ < endTime_;
}

bool Time::loop()
{
    readIfModified();
    if (stopAt_ == StopAt::noWriteNow || !running()) return false;
    advance();
    // writeNow: finish this step with a write, then stop.
    if (stopAt_ == StopAt::writeNow) writeAndStop();
    return true;
}

void Time::advance()
{
    deltaT0_ = deltaT_;
    // The last step lands exactly on endTime instead of overshooting it.
    if (value_ + deltaT_ * (1 + 1e-6) >= endTime_)
    {
        deltaT_ = endTime_ - value_;
        value_ = endTime_;
    }
    else value_ += deltaT_;
    ++timeIndex_;
    writeTime_ = false;
    switch (writeControl_)
    {
        case WriteControl::timeStep:
            writeTime_ = timeIndex_ % long(writeInterval_) == 0;
            break;
        case WriteControl::runTime:
        case WriteControl::adjustableRunTime:
        {
            const long index = runTimeWriteIndex(deltaT_);
            if (index > writeTimeIndex_)
            {
                writeTime_ = true;
                writeTimeIndex_ = index;
            }
            break;
        }
        case WriteControl::clockTime:
        case WriteControl::cpuTime:
        {
            const double elapsed = writeControl_ == WriteControl::clockTime ? elapsedClockTime() : elapsedCpuTime();
            const long index = long(std::floor(elapsed / writeInterval_));
            if (index > writeTimeIndex_)
            {
                writeTime_ = true;
                writeTimeIndex_ = index;
            }
            if (masterDecides_) writeTime_ = masterDecides_(writeTime_);
            break;
        }
    }
    // The last step always writes, so that every finished run can be continued (reaching
    // endTime, not running() which a stop request also ends: that write is not on the schedule).
    const bool atEnd = value_ + 1e-6 * deltaT_ >= endTime_;
    if (atEnd) writeTime_ = true;
    // Writes by clockTime or cpuTime fall on steps that depend on the machine's speed, so
    // another run meets them elsewhere: they are not on the steps' schedule either.
    const bool byClock = writeControl_ == WriteControl::clockTime || writeControl_ == WriteControl::cpuTime;
    scheduledWrite_ = atEnd || (writeTime_ && !byClock);
    if (stopAt_ == StopAt::nextWrite && writeTime_) stopRequested_ = true;
    if (stopRequested_) writeTime_ = true;
}

void Time::writeAndStop()
{
    stopRequested_ = true;
    writeTime_ = true;
}

bool Time::setDeltaT(double stableDeltaT)
{
    if (!(stableDeltaT > 0) || !std::isfinite(stableDeltaT))
        throw FatalError("time step " + numberText(stableDeltaT) + " proposed at t = " + timeName()
                         + " is not a positive finite number");
    lastStableDeltaT_ = stableDeltaT;
    const double grown = 1.2 * deltaT_;
    if (adjustTimeStep_)
        deltaT_ = std::min({stableDeltaT, grown, maxDeltaT_});
    else
        deltaT_ = std::min(requestedDeltaT_, stableDeltaT);
    // Growing back towards the step taken before a trim to a write time is the stable step's
    // choice too (the trim only spread an interval evenly; steps trimmed alike differ by round-off).
    const bool stableChose = deltaT_ == stableDeltaT || (deltaT_ == grown && grown <= (1 + 1e-9) * untrimmedDeltaT_ && grown < maxDeltaT_);
    untrimmedDeltaT_ = deltaT_;
    adjustToWriteTimes();
    return stableChose;
}

void Time::adjustToWriteTimes()
{
    if (adjustTimeStep_ && writeControl_ == WriteControl::adjustableRunTime)
    {
        const double toNextWrite = std::max(0.0, (writeTimeIndex_ + 1) * writeInterval_ - value_);
        const double steps = toNextWrite / deltaT_ - 1e-10;
        if (steps < 1e15)
        {
            const double stepsToWrite = std::floor(steps) + 1;
            deltaT_ = toNextWrite / stepsToWrite;
        }
    }
    // Spread the remaining time evenly over the last steps, so the run does not end on a sliver.
    const double toEnd = endTime_ - value_;
    if (adjustTimeStep_ && toEnd > 0 && toEnd < 3 * deltaT_)
        deltaT_ = toEnd / std::ceil(toEnd / deltaT_ - 1e-10);
}

void Time::recordWrite(const std::string& name)
{
    writtenTimes_.push_back(name);
    if (purgeWrite_ > 0)
    {
        while (long(writtenTimes_.size()) > purgeWrite_)
        {
            fs::remove_all(timesDir_ / writtenTimes_.front());
            writtenTimes_.pop_front();
        }
    }
}

double Time::elapsedClockTime() const
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - clockStart_).count();
}

double Time::elapsedCpuTime() const
{
    return double(std::clock() - cpuStart_) / CLOCKS_PER_SEC;
}

void Time::printExecutionTime(std::ostream& os) const
{
    os << "ExecutionTime = " << std::setprecision(6) << elapsedCpuTime() << " s  ClockTime = "
       << std::llround(elapsedClockTime()) << " s\n\n";
}

}  // namespace sphdem
