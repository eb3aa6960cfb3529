// decomposePar: cuts a case's time into the subdomains of system/decomposeParDict, as OpenFOAM's
// decomposePar does: processor<N>/<time>/<set>/ with the particles each subdomain owns (every set
// cut by the same subdomains, balanced by the sets' weights), their contact histories and
// uniform/. By default the start time of controlDict; -time and -latestTime choose others. A case
// already decomposed is refused unless -force, which removes the old processor directories once
// every selected time has been read and cut. -particleDist also writes the particles with the
// subdomain of each (VTK/decomposition/<set>_<time>.vtp, field `processor`) to look at in
// ParaView, as OpenFOAM's -cellDist does for cells.

#include "CaseDecomposition.H"
#include "error/FatalError.H"
#include "global/ArgList.H"
#include "io/VTKWriter.H"
#include "profiling/PhaseTimers.H"
#include "time/Time.H"
#include "time/TimeSelector.H"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>

using namespace sphdem;
namespace fs = std::filesystem;

namespace
{

// OpenFOAM's summary: each subdomain's particles and ghosts (as its processor faces), then the
// largest weight against the mean and the ghosts against the owned particles.
void report(const std::vector<SubdomainSummary>& summary, const InteractionRange& range)
{
    double total = 0, largest = 0;
    std::size_t owned = 0, ghosts = 0;
    for (std::size_t p = 0; p < summary.size(); ++p)
    {
        std::cout << "\nProcessor " << p << "\n    Number of particles:";
        for (const auto& [set, n] : summary[p].particles) std::cout << ' ' << set << ' ' << n, owned += n;
        std::cout << "\n    Weight: " << summary[p].weight << "\n    Ghosts: " << summary[p].ghosts << '\n';
        total += summary[p].weight;
        largest = std::max(largest, summary[p].weight);
        ghosts += summary[p].ghosts;
    }
    const double mean = total / double(summary.size());
    std::cout << "\nLargest subdomain weight = " << largest << " (" << std::fixed << std::setprecision(1)
              << (mean > 0 ? 100 * (largest / mean - 1) : 0.0) << "% above the mean)\nGhosts = " << ghosts << " ("
              << (owned > 0 ? 100.0 * double(ghosts) / double(owned) : 0.0) << "% of the particles), within "
              << std::defaultfloat << std::setprecision(6) << range.widest() << " m (" << range.describe() << ")\n";
}

std::vector<std::pair<double, std::string>> selectedTimes(const ArgList& args, const Time& time)
{
    if (args.found("time") || args.found("latestTime")) return timeSelector::select(args);
    if (!fs::is_directory(time.timePath()))
        throw FatalError(time.timePath().string(), 0, "start time directory not found (run createParticles first)");
    return {{time.value(), time.timeName()}};
}

// Each set of a cut time with its particles' subdomains, for ParaView.
template<int Dim>
void writeParticleDistribution(const fs::path& caseDir, const DecomposedTime<Dim>& cut)
{
    for (std::size_t s = 0; s < cut.sets.size(); ++s)
    {
        ParticleSet<Dim> set(cut.sets[s]);
        auto& processor = set.template addField<label>("processor");
        std::copy(cut.subdomain[s].begin(), cut.subdomain[s].end(), processor.begin());
        const fs::path file = caseDir / "VTK" / "decomposition" / (set.name() + "_" + cut.timeName + ".vtp");
        writeVTP(set, file, {"id", "processor"});
        std::cout << "Wrote " << file.string() << '\n';
    }
}

// Every selected time is read and cut before anything is removed or written: a damaged time or
// contact history stops decomposePar with the old subdomains as they were.
template<int Dim>
void decompose(const ArgList& args, const DecompositionSettings& settings, const Time& time,
               const std::vector<std::pair<double, std::string>>& times, PhaseTimers& timers)
{
    const fs::path caseDir = args.caseDir();
    std::vector<DecomposedTime<Dim>> cuts;
    {
        PhaseTimers::Scope s(timers, timers.phase("decomposition"));
        for (const auto& [value, name] : times) cuts.push_back(decomposeTime<Dim>(caseDir, name, settings));
    }
    PhaseTimers::Scope s(timers, timers.phase("output"));
    if (const int existing = processorCount(caseDir); existing > 0)
    {
        std::cout << "Removing " << existing << " existing processor directories (-force)\n";
        for (int p = 0; p < existing; ++p) fs::remove_all(processorDirectory(caseDir, p));
    }
    for (const auto& cut : cuts)
    {
        std::cout << "\nDecomposing time = " << cut.timeName << '\n';
        report(writeSubdomains(caseDir, cut, settings, streamFormat(time.writeFormat())), cut.range);
        if (args.found("particleDist")) writeParticleDistribution(caseDir, cut);
    }
}

}  // namespace

int main(int argc, char** argv)
{
    try
    {
        ArgList args("decomposePar", "Cuts a case's time into the subdomains of system/decomposeParDict (processor<N>/<time>/).");
        args.addDictOption("system/decomposeParDict");
        timeSelector::addOptions(args, "decompose");
        args.addBoolOption("force", "remove the processor directories of an earlier decomposition");
        args.addBoolOption("particleDist", "also write each set with its particles' subdomains, VTK/decomposition/<set>_<time>.vtp");
        args.addNote("Without -time or -latestTime the start time of system/controlDict is decomposed.\n"
                     "Methods: rcb, rib, hsfc (Zoltan's geometric partitioners); see doc/parallel.md.\n"
                     "reconstructPar merges processor times back.");
        if (!args.parse(argc, argv)) return 0;
        args.printBanner(std::cout);
        const auto start = std::chrono::steady_clock::now();
        const DecompositionSettings settings = DecompositionSettings::read(args.dictPath());
        const Time time(args.caseDir());
        const int existing = processorCount(args.caseDir());
        if (existing > 0 && !args.found("force"))
            throw FatalError(processorDirectory(args.caseDir(), 0).string(), 0,
                             "the case is already decomposed into " + std::to_string(existing)
                                 + " subdomains: use -force to remove them and decompose again");
        std::cout << "Decomposing into " << settings.subdomains << " subdomains by " << settings.method->describe()
                  << " (" << settings.methodName << ")\n";
        PhaseTimers timers;
        const auto times = selectedTimes(args, time);
        if (timeDirectoryDimension(args.caseDir() / times.front().second) == 2) decompose<2>(args, settings, time, times, timers);
        else decompose<3>(args, settings, time, times, timers);
        timers.report(std::cout, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        std::cout << "\nEnd\n";
        return 0;
    }
    catch (const std::exception& e)
    {
        return reportFatalError(e);
    }
}
