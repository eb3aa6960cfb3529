#include "TimeSelector.H"
#include "Time.H"
#include "error/FatalError.H"
#include "global/ArgList.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace sphdem::timeSelector
{

void addOptions(ArgList& args, const std::string& verb, bool zeroOptional)
{
    args.addOption("time", "ranges", "times to " + verb + ": values and inclusive ranges, e.g. '0.1,0.5:1' or ':0.2'",
                   "Time selection");
    args.addBoolOption("latestTime", verb + " the latest time only", "Time selection");
    if (zeroOptional) args.addBoolOption("withZero", "include the 0 directory (left out by default)", "Time selection");
}

namespace
{

using Range = std::pair<double, double>;

// The whole of `text` as a number (std::stod alone reads "0.1-0.2" as 0.1).
double number(const std::string& text)
{
    std::size_t used = 0;
    const double value = std::stod(text, &used);
    if (used != text.size()) throw std::invalid_argument(text);
    return value;
}

std::vector<Range> ranges(const std::string& text)
{
    std::vector<Range> result;
    std::string spec = text;
    std::replace(spec.begin(), spec.end(), ',', ' ');
    std::istringstream is(spec);
    constexpr double big = std::numeric_limits<double>::max();
    for (std::string item; is >> item;)
    {
        const auto colon = item.find(':');
        try
        {
            const double lo = colon == 0 ? -big : number(item.substr(0, colon));
            const double hi = colon == std::string::npos ? lo : colon + 1 == item.size() ? big : number(item.substr(colon + 1));
            result.emplace_back(lo, hi);
        }
        catch (const std::exception&)
        {
            throw FatalError("-time '" + text + "': expected times and ranges such as 0.1,0.5:1 (found '" + item + "')");
        }
    }
    return result;
}

// Within the printed precision of a time name.
bool inRange(double t, const Range& r)
{
    const auto slack = [](double v) { return 1e-12 * std::max(1.0, std::abs(v)); };
    return t >= r.first - slack(r.first) && t <= r.second + slack(r.second);
}

using TimeList = std::vector<std::pair<double, std::string>>;

void warnIfNotReconstructed(const std::filesystem::path& caseDir, const TimeList& caseTimes)
{
    const std::filesystem::path first = caseDir / "processor0";
    if (!std::filesystem::is_directory(first)) return;
    TimeList missing;
    for (const auto& t : Time::timeDirectories(first))
        if (std::none_of(caseTimes.begin(), caseTimes.end(), [&](const auto& c) { return c.second == t.second; })) missing.push_back(t);
    if (missing.empty()) return;
    warning(caseDir.string() + " is decomposed, and processor0 holds " + std::to_string(missing.size()) + " time(s) the case does not ("
            + (missing.size() > 1 ? "the first " + missing.front().second + ", the last " + missing.back().second : missing.front().second)
            + "): run reconstructPar to have them here (sphdemListTimes -processor lists them)");
}

TimeList selectAmong(const ArgList& args, TimeList all, const std::string& where, bool zeroOptional)
{
    if (zeroOptional && !args.found("withZero"))
        all.erase(std::remove_if(all.begin(), all.end(), [](const auto& t) { return t.first == 0; }), all.end());
    if (all.empty())
        throw FatalError(where, 0,
                         zeroOptional && !args.found("withZero") ? "the case has no time directory but 0 (-withZero lists it)"
                                                                 : "the case has no time directory");
    if (args.found("latestTime")) return {all.back()};
    if (!args.found("time")) return all;
    const std::vector<Range> wanted = ranges(args.option("time"));
    std::vector<std::pair<double, std::string>> chosen;
    for (const auto& t : all)
        if (std::any_of(wanted.begin(), wanted.end(), [&](const Range& r) { return inRange(t.first, r); })) chosen.push_back(t);
    if (chosen.empty()) throw FatalError("-time '" + args.option("time") + "': no time directory of " + where + " matches");
    return chosen;
}

}  // namespace

TimeList select(const ArgList& args, bool zeroOptional)
{
    const TimeList all = Time::timeDirectories(args.caseDir());
    warnIfNotReconstructed(args.caseDir(), all);
    return selectAmong(args, all, args.caseDir().string(), zeroOptional);
}

TimeList select(const ArgList& args, const std::filesystem::path& directory, bool zeroOptional)
{
    return selectAmong(args, Time::timeDirectories(directory), directory.string(), zeroOptional);
}

TimeList select(const ArgList& args, const std::vector<std::filesystem::path>& directories, bool zeroOptional)
{
    TimeList all;
    for (const auto& directory : directories)
        for (const auto& t : Time::timeDirectories(directory))
            if (std::none_of(all.begin(), all.end(), [&](const auto& a) { return a.second == t.second; })) all.push_back(t);
    std::sort(all.begin(), all.end());
    // ("case/processor0 .. processor3")
    const std::string where = directories.front().string() + (directories.size() > 1 ? " .. " + directories.back().filename().string() : "");
    return selectAmong(args, all, where, zeroOptional);
}

}  // namespace sphdem::timeSelector
