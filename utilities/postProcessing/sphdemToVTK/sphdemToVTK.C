// sphdemToVTK: the native time directories of a case to ParaView's VTK, as foamToVTK does for
// OpenFOAM: VTK/<set>_<index>.vtp per set and time, and VTK/<set>.pvd series that keep the
// entries of other times (so it adds to what isphDem wrote, or rewrites chosen times with
// chosen fields). Times: all (the default), -time '0.1,0.5:1' (values and inclusive ranges),
// -latestTime; -sets and -fields restrict what is written. Everything asked for is checked
// before a file is written.

#include "error/FatalError.H"
#include "global/ArgList.H"
#include "io/NativeFieldIO.H"
#include "io/VTKWriter.H"
#include "profiling/PhaseTimers.H"
#include "time/Time.H"
#include "time/TimeSelector.H"
#include "dictionary/Dictionary.H"
#include "runTimeSelection/RunTimeSelection.H"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <limits>
#include <map>

using namespace sphdem;
namespace fs = std::filesystem;

namespace
{

// A word list "(a b c)" (or "a b c") from the command line, read as a dictionary list.
std::vector<std::string> words(const std::string& option, const std::string& text)
{
    const std::string list = text.find('(') == std::string::npos ? "(" + text + ")" : text;
    return Dictionary::parse(option + " " + list + ";", "-" + option).get<std::vector<std::string>>(option);
}

// The time index a solver recorded in <time>/uniform/time, or the time's position among all the
// case's times (not among those selected: file names must not collide across conversions).
long timeIndex(const fs::path& timeDir, long fallback)
{
    const fs::path state = timeDir / "uniform" / "time";
    return fs::exists(state) ? long(Dictionary::read(state).get<label>("index")) : fallback;
}

template<int Dim>
void convert(const ArgList& args, const std::vector<std::pair<double, std::string>>& times)
{
    const fs::path caseDir = args.caseDir();
    const std::vector<std::string> onlySets = args.found("sets") ? words("sets", args.option("sets")) : std::vector<std::string>{};
    const std::vector<std::string> onlyFields = args.found("fields") ? words("fields", args.option("fields")) : std::vector<std::string>{};
    // Check every selected time's sets and fields before writing anything.
    std::vector<std::vector<ParticleSet<Dim>>> data;
    for (const auto& [t, name] : times)
    {
        std::cout << "    reading " << name << " [" << data.size() + 1 << '/' << times.size() << "]\n";
        data.push_back(readTimeDirectory<Dim>(caseDir / name));
        std::vector<std::string> names, fields;
        for (const auto& s : data.back())
        {
            names.push_back(s.name());
            fields.insert(fields.end(), s.fieldNames().begin(), s.fieldNames().end());
        }
        for (const std::string& s : onlySets)
            if (std::find(names.begin(), names.end(), s) == names.end())
                unknownSelection("particle set", s, names, (caseDir / name).string(), 0, "-sets");
        for (const std::string& f : onlyFields)
            if (std::find(fields.begin(), fields.end(), f) == fields.end())
            {
                std::sort(fields.begin(), fields.end());
                fields.erase(std::unique(fields.begin(), fields.end()), fields.end());
                unknownSelection("field", f, fields, (caseDir / name).string(), 0, "-fields");
            }
    }
    const auto all = Time::timeDirectories(caseDir);
    std::map<std::string, PVDSeries> series;
    for (std::size_t k = 0; k < times.size(); ++k)
    {
        const auto position = std::find_if(all.begin(), all.end(), [&](const auto& t) { return t.second == times[k].second; });
        const long index = timeIndex(caseDir / times[k].second, long(position - all.begin()));
        for (const ParticleSet<Dim>& set : data[k])
        {
            if (!onlySets.empty() && std::find(onlySets.begin(), onlySets.end(), set.name()) == onlySets.end()) continue;
            std::vector<std::string> fields;  // those of the set that were asked for (all by default)
            for (const std::string& f : onlyFields)
                if (set.hasField(f)) fields.push_back(f);
            if (!onlyFields.empty() && fields.empty()) fields.push_back("id");  // positions and ids only
            const std::string file = set.name() + "_" + std::to_string(index) + ".vtp";
            writeVTP(set, caseDir / "VTK" / file, fields);
            auto it = series.find(set.name());
            if (it == series.end())
                it = series.emplace(set.name(), PVDSeries(caseDir / "VTK" / (set.name() + ".pvd"), std::numeric_limits<double>::max())).first;
            it->second.add(times[k].first, file);
            std::cout << "    [" << k + 1 << '/' << times.size() << "] " << set.name() << " at " << times[k].second << ": "
                      << set.size() << " particles -> VTK/" << file << '\n';
        }
    }
}

}  // namespace

int main(int argc, char** argv)
{
    try
    {
        ArgList args("sphdemToVTK", "Writes the case's time directories to VTK (VTK/<set>_<index>.vtp, VTK/<set>.pvd) for ParaView.");
        timeSelector::addOptions(args, "convert");
        args.addOption("sets", "(names)", "only these particle sets, e.g. '(water beads)'");
        args.addOption("fields", "(names)", "only these fields (positions always), e.g. '(p U)'");
        args.addNote("The series VTK/<set>.pvd keep the entries of times not converted; a converted time replaces its entry.");
        if (!args.parse(argc, argv)) return 0;
        args.printBanner(std::cout);
        const auto start = std::chrono::steady_clock::now();
        PhaseTimers timers;
        const auto times = timeSelector::select(args);
        std::cout << "Converting " << times.size() << " time(s)\n";
        {
            PhaseTimers::Scope s(timers, timers.phase("output"));
            if (timeDirectoryDimension(args.caseDir() / times.front().second) == 2) convert<2>(args, times);
            else convert<3>(args, times);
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
