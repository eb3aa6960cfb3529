#include "RunProgress.H"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>

namespace sphdem
{

RunProgress::RunProgress(double interval, double startTime, long startIndex, double wallStart)
    : interval_(interval), startTime_(startTime), wallStart_(wallStart), lastLine_(wallStart), startIndex_(startIndex)
{
}

double RunProgress::remaining(double time, double endTime, double wall) const
{
    const double simulated = time - startTime_;
    if (!(simulated > 0)) return std::numeric_limits<double>::infinity();
    return std::max(0.0, endTime - time) * (wall - wallStart_) / simulated;
}

namespace
{

// The share of the run done, from its start time: "25.0%".
std::string percent(double time, double startTime, double endTime)
{
    const double span = endTime - startTime;
    const double done = span > 0 ? 100 * std::min(1.0, (time - startTime) / span) : 100;
    char text[16];
    std::snprintf(text, sizeof text, done >= 99.95 ? "%.0f%%" : "%.1f%%", done);
    return text;
}

std::string rate(long steps, double seconds)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.3g steps/s", seconds > 0 ? steps / seconds : 0.0);
    return text;
}

}  // namespace

void RunProgress::update(std::ostream& os, double time, double endTime, long timeIndex, double wall)
{
    if (wall - lastLine_ < interval_) return;
    lastLine_ = wall;
    const double left = remaining(time, endTime, wall);
    os << "Progress: t = " << time << " of " << endTime << " s (" << percent(time, startTime_, endTime) << "), step "
       << timeIndex << ", " << rate(timeIndex - startIndex_, wall - wallStart_) << ", clock "
       << formatDuration(wall - wallStart_) << ", ETA " << (std::isfinite(left) ? formatDuration(left) : "unknown")
       << '\n';
}

void RunProgress::finish(std::ostream& os, double time, double endTime, long timeIndex, double wall) const
{
    os << "Progress: t = " << time << " of " << endTime << " s (" << percent(time, startTime_, endTime) << "), "
       << timeIndex - startIndex_ << " steps in " << formatDuration(wall - wallStart_) << " ("
       << rate(timeIndex - startIndex_, wall - wallStart_) << ")\n";
}

std::string formatDuration(double seconds)
{
    char text[32];
    const long s = std::lround(std::max(0.0, seconds));
    if (seconds < 99.5) std::snprintf(text, sizeof text, seconds < 9.95 ? "%.1f s" : "%.0f s", std::max(0.0, seconds));
    else if (s < 3600) std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
    else std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
    return text;
}

}  // namespace sphdem
