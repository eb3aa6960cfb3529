#pragma once
// The time selection of the utilities that work on a case's written times, as OpenFOAM's
// timeSelector: -time '0.1,0.5:1' (values and inclusive ranges, open-ended as ':0.2' or '0.5:'),
// -latestTime, and with -withZero also the 0 directory, which is left out by default where a
// utility says so (the initial state, as foamListTimes leaves it out).

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sphdem
{

class ArgList;

namespace timeSelector
{

// Adds -time and -latestTime (and -withZero where the 0 directory is left out by default).
void addOptions(ArgList& args, const std::string& verb, bool zeroOptional = false);

// The case's time directories the options select, in time order: (value, directory name).
// Throws a FatalError when the case has none or the selection matches none. Warns when the case
// is decomposed and its processor directories hold times the case does not (a run in parallel
// not yet reconstructed: what the user asked for is most likely there).
std::vector<std::pair<double, std::string>> select(const ArgList& args, bool zeroOptional = false);
// The same among the time directories of `directory` (a decomposed case's processor0).
std::vector<std::pair<double, std::string>> select(const ArgList& args, const std::filesystem::path& directory,
                                                   bool zeroOptional = false);
// The same among the times any of `directories` (at least one) has: every processor directory of a case.
std::vector<std::pair<double, std::string>> select(const ArgList& args, const std::vector<std::filesystem::path>& directories,
                                                   bool zeroOptional = false);

}  // namespace timeSelector

}  // namespace sphdem
