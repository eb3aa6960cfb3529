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

}  // namespace

std::vector<std::pair<double, std::string>> select(const ArgList& args, bool zeroOptional)
{
    return select(args, args.caseDir(), zeroOptional);
}

std::vector<std::pair<double, std::string>> select(const ArgList& args, const std::filesystem::path& directory,
                                                   bool zeroOptional)
{
    auto all = Time::timeDirectories(directory);
    if (zeroOptional && !args.found("withZero"))
        all.erase(std::remove_if(all.begin(), all.end(), [](const auto& t) { return t.first == 0; }), all.end());
    if (all.empty())
        throw FatalError(directory.string(), 0,
                         zeroOptional && !args.found("withZero") ? "the case has no time directory but 0 (-withZero lists it)"
                                                                 : "the case has no time directory");
    if (args.found("latestTime")) return {all.back()};
    if (!args.found("time")) return all;
    const std::vector<Range> wanted = ranges(args.option("time"));
    std::vector<std::pair<double, std::string>> chosen;
    for (const auto& t : all)
        if (std::any_of(wanted.begin(), wanted.end(), [&](const Range& r) { return inRange(t.first, r); })) chosen.push_back(t);
    if (chosen.empty()) throw FatalError("-time '" + args.option("time") + "': no time directory of " + directory.string() + " matches");
    return chosen;
}

}  // namespace sphdem::timeSelector
