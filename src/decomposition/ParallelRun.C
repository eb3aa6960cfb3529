#include "ParallelRun.H"
#include "CaseDecomposition.H"
#include "MpiReductions.H"
#include "error/FatalError.H"
#include "parallel/MpiSingleton.H"
#include "primitives/NumberText.H"
#include "profiling/PhaseTimers.H"

#include <mpi.h>

#include <iomanip>
#include <iostream>
#include <vector>

namespace sphdem
{

ParallelRun::ParallelRun(const std::filesystem::path& caseDir)
{
    ensureMpiInitialised("-parallel");
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    const int processors = processorCount(caseDir);
    if (processors == 0)
        throw FatalError(caseDir.string(), 0, "-parallel: the case is not decomposed (no processor directories): run decomposePar first");
    if (processors != size_)
        throw FatalError((caseDir / "processor0").string(), 0, "-parallel: the case is decomposed into " + std::to_string(processors)
                                                                  + " subdomains, but this run has " + std::to_string(size_)
                                                                  + " processes: run with mpirun -np " + std::to_string(processors)
                                                                  + ", or decomposePar -force for " + std::to_string(size_));
    processorDir_ = processorDirectory(caseDir, rank_);
    if (!master()) log_ = std::cout.rdbuf(&discard_);
}

ParallelRun::~ParallelRun()
{
    if (log_) std::cout.rdbuf(log_);
}

void ParallelRun::describe(std::ostream& os) const
{
    os << "Parallel: " << size_ << " processes (processor0 .. processor" << size_ - 1 << ")\n";
}

void ParallelRun::checkSameStart(double time, const std::string& timeName) const
{
    const double earliest = allReduce(time, MPI_DOUBLE, MPI_MIN), latest = allReduce(time, MPI_DOUBLE, MPI_MAX);
    if (earliest == latest) return;
    throw FatalError((processorDir_ / timeName).string(), 0, "processor" + std::to_string(rank_) + " starts from time " + timeName
                                                               + ", but not every processor does (from " + numberText(earliest)
                                                               + " to " + numberText(latest) + " s): a run stopped while writing "
                                                               "leaves its last time on some processors only; remove that time from "
                                                               "the processors that have it (sphdemListTimes -processor -latestTime -rm), "
                                                               "or start from an earlier time they all have");
}

void ParallelRun::reportPhases(std::ostream& os, const PhaseTimers& timers) const
{
    const std::size_t n = timers.size();
    std::vector<double> mine(n), all(n * std::size_t(size_));
    for (std::size_t p = 0; p < n; ++p) mine[p] = timers.secondsOf(p);
    MPI_Gather(mine.data(), int(n), MPI_DOUBLE, all.data(), int(n), MPI_DOUBLE, 0, MPI_COMM_WORLD);
    os << "\nWall time per phase per process [s]\n    " << std::left << std::setw(28) << "phase" << std::right;
    for (int r = 0; r < size_; ++r) os << std::setw(12) << ("processor" + std::to_string(r));
    os << '\n' << std::fixed << std::setprecision(3);
    for (std::size_t p = 0; p < n; ++p)
    {
        os << "    " << std::left << std::setw(28) << timers.name(p) << std::right;
        for (int r = 0; r < size_; ++r) os << std::setw(12) << all[std::size_t(r) * n + p];
        os << '\n';
    }
    os << std::defaultfloat;
}

bool ParallelRun::fromMaster(bool value) const
{
    int v = value;
    MPI_Bcast(&v, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return v != 0;
}

bool ParallelRun::anyProcess(bool value) const
{
    return allReduce(int(value), MPI_INT, MPI_LOR) != 0;
}

void ParallelRun::abort(int code, bool everyProcess) const
{
    std::cerr.flush();
    if (everyProcess) MPI_Barrier(MPI_COMM_WORLD);
    MPI_Abort(MPI_COMM_WORLD, code);
    std::abort();
}

}  // namespace sphdem
