#pragma once
// This process's part of a run in parallel (mpirun -np N isphDem -parallel), as OpenFOAM's: MPI
// started, the process's rank and its processor<rank> directory of the decomposed case (from
// decomposePar; its times are read and written there), and the log from the master (rank 0)
// only. An error on any process stops them all: the others would wait for it for ever.

#include <filesystem>
#include <iosfwd>
#include <streambuf>

namespace sphdem
{

class ParallelRun
{
public:
    // FatalError when the case has no processor directories, or not one per process.
    explicit ParallelRun(const std::filesystem::path& caseDir);
    ~ParallelRun();
    ParallelRun(const ParallelRun&) = delete;
    ParallelRun& operator=(const ParallelRun&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }
    bool master() const { return rank_ == 0; }
    const std::filesystem::path& processorDir() const { return processorDir_; }
    // "Parallel: 2 processes (processor0 .. processor1)"
    void describe(std::ostream& os) const;
    // FatalError on every process unless all start from the same time (a run killed while
    // writing may have left its last time on some processor directories only).
    void checkSameStart(double time, const std::string& timeName) const;
    // The wall time of each phase on each process (the master's table shows one process): where
    // the processes wait for each other.
    void reportPhases(std::ostream& os, const class PhaseTimers& timers) const;
    // The master's `value` on every process; whether any process's `value` is true.
    bool fromMaster(bool value) const;
    bool anyProcess(bool value) const;
    // After an error has been reported: stops every process with `code`. An error every process
    // meets together (a non-finite state: each writes its offending particles first) waits for
    // all of them; any other stops the others at once (they may be waiting for this one).
    [[noreturn]] void abort(int code, bool everyProcess) const;

private:
    int rank_ = 0, size_ = 1;
    std::filesystem::path processorDir_;
    // The non-master processes' log goes nowhere.
    struct Discard : std::streambuf
    {
        int overflow(int c) override { return c; }
    } discard_;
    std::streambuf* log_ = nullptr;
};

}  // namespace sphdem
