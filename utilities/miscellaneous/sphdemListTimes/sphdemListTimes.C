// sphdemListTimes: the time directories of a case, one name a line, as OpenFOAM's foamListTimes
// (no banner, so that scripts read its output): all but 0 by default; -time, -latestTime,
// -withZero select; -rm removes the selected directories instead of listing them.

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
        args.addNote("Examples:\n  sphdemListTimes -latestTime          the latest time's name\n"
                     "  sphdemListTimes -time 0.5: -rm       removes every time from 0.5 s on");
        if (!args.parse(argc, argv)) return 0;
        for (const auto& [value, name] : timeSelector::select(args, true))
        {
            if (args.found("rm")) std::filesystem::remove_all(args.caseDir() / name);
            else std::cout << name << '\n';
        }
        return 0;
    }
    catch (const std::exception& e)
    {
        return reportFatalError(e);
    }
}
