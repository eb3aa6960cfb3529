// sphdemListTimes: the time directories of a case, one name a line, as OpenFOAM's foamListTimes
// (no banner, so that scripts read its output): all but 0 by default; -time, -latestTime,
// -withZero select; -rm removes the selected directories instead of listing them; -processor
// does both for the processor directories of a decomposed case.

#include "CaseDecomposition.H"
#include "error/FatalError.H"
#include "global/ArgList.H"
#include "time/TimeSelector.H"

#include <filesystem>
#include <iostream>

using namespace sphdem;

int main(int argc, char** argv)
{
    try
    {
        ArgList args("sphdemListTimes", "Lists the time directories of a case (as foamListTimes), or removes them with -rm.");
        timeSelector::addOptions(args, "list", true);
        args.addBoolOption("rm", "remove the selected time directories instead of listing them");
        args.addBoolOption("processor", "the times of the processor directories (those any of them has), and -rm removes them from each");
        args.addNote("Examples:\n  sphdemListTimes -latestTime          the latest time's name\n"
                     "  sphdemListTimes -time 0.5: -rm       removes every time from 0.5 s on\n"
                     "  sphdemListTimes -processor -latestTime -rm\n"
                     "                                       removes the last time of a decomposed run (one a kill left\n"
                     "                                       on some processors only)");
        if (!args.parse(argc, argv)) return 0;
        std::vector<std::filesystem::path> directories{args.caseDir()};
        if (args.found("processor"))
        {
            directories.clear();
            const int processors = processorCount(args.caseDir());
            if (processors == 0)
                throw FatalError(args.caseDir().string(), 0, "-processor: the case is not decomposed (no processor directories)");
            for (int p = 0; p < processors; ++p) directories.push_back(processorDirectory(args.caseDir(), p));
        }
        const auto times = args.found("processor") ? timeSelector::select(args, directories, true) : timeSelector::select(args, true);
        for (const auto& [value, name] : times)
        {
            if (!args.found("rm")) std::cout << name << '\n';
            else
                for (const auto& directory : directories) std::filesystem::remove_all(directory / name);
        }
        return 0;
    }
    catch (const std::exception& e)
    {
        return reportFatalError(e);
    }
}
