// reconstructPar: merges the processor<N>/<time>/ of a decomposed case back into <time>/, as
// OpenFOAM's reconstructPar does: every set's pieces joined and ordered by particle id, the
// contact histories merged, uniform/ from processor0. All times by default; -time, -latestTime
// choose; -newTimes skips times the case already has. Each time is checked whole before it is
// written, and written atomically.

#include "CaseDecomposition.H"
#include "error/FatalError.H"
#include "global/ArgList.H"
#include "profiling/PhaseTimers.H"
#include "time/Time.H"
#include "time/TimeSelector.H"

#include <chrono>
#include <iostream>

using namespace sphdem;
namespace fs = std::filesystem;

namespace
{

template<int Dim>
void reconstruct(const fs::path& caseDir, const std::string& name, int processors, StreamFormat format)
{
    std::cout << "Reconstructing time = " << name << ':';
    for (const auto& [set, n] : reconstructTime<Dim>(caseDir, name, processors, format)) std::cout << ' ' << set << ' ' << n;
    std::cout << '\n';
}

}  // namespace

int main(int argc, char** argv)
{
    try
    {
        ArgList args("reconstructPar", "Merges the processor<N>/<time>/ of a decomposed case back into <time>/.");
        timeSelector::addOptions(args, "reconstruct");
        args.addBoolOption("newTimes", "only the times the case does not have yet");
        args.addNote("Then sphdemToVTK writes the merged times for ParaView.");
        if (!args.parse(argc, argv)) return 0;
        args.printBanner(std::cout);
        const auto start = std::chrono::steady_clock::now();
        const fs::path caseDir = args.caseDir();
        const int processors = processorCount(caseDir);
        if (processors == 0)
            throw FatalError(caseDir.string(), 0, "has no processor directories: the case is not decomposed (decomposePar)");
        const Time time(caseDir);
        const StreamFormat format = streamFormat(time.writeFormat());
        std::cout << "Merging " << processors << " subdomains\n";
        PhaseTimers timers;
        for (const auto& [value, name] : timeSelector::select(args, processorDirectory(caseDir, 0)))
        {
            if (args.found("newTimes") && fs::is_directory(caseDir / name)) continue;
            PhaseTimers::Scope s(timers, timers.phase("reconstruction"));
            if (timeDirectoryDimension(processorDirectory(caseDir, 0) / name) == 2) reconstruct<2>(caseDir, name, processors, format);
            else reconstruct<3>(caseDir, name, processors, format);
        }
        timers.report(std::cout, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        std::cout << "\nEnd\n";
        return 0;
    }
    catch (const std::exception& e)
    {
        return reportFatalError(e);
    }
}
