#include "WaterLevel.H"

#include "sampling/WaterSampler.H"

#include "error/FatalError.H"
#include "runTimeSelection/RunTimeSelection.H"

#include <algorithm>
#include <cmath>

namespace sphdem
{

template<int Dim>
WaterLevel<Dim>::WaterLevel(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context)
    : PointFunctionObject<Dim>(name, dict, context, "locations", "Gauge"),
      top_(selectNamedOrDefault<bool>(dict, "mode", {{"bed", false}, {"top", true}}, "waterLevel mode", false))
{}

template<int Dim>
std::vector<std::string> WaterLevel<Dim>::describe(const RunState<Dim>& s) const
{
    std::vector<std::string> lines{std::string("height of the ") + (top_ ? "top of the water (mode top)" : "water standing on the bed (mode bed)")
                                   + " above each gauge's foot, against gravity [m]"};
    const std::vector<std::string> points = PointFunctionObject<Dim>::describe(s);
    lines.insert(lines.end(), points.begin(), points.end());
    return lines;
}

template<int Dim>
std::vector<std::string> WaterLevel<Dim>::columns(const RunState<Dim>&) const
{
    std::vector<std::string> c;
    for (std::size_t k = 0; k < this->points().size(); ++k) c.push_back("height(" + std::to_string(k) + ")");
    return c;
}

namespace
{

// The height between wet (lo) and dry (hi), bisected to a hundredth of a spacing.
template<class Wet>
double bisect(const Wet& wet, double lo, double hi, double spacing)
{
    while (hi - lo > 0.01 * spacing)
    {
        const double mid = 0.5 * (lo + hi);
        (wet(mid) ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

// Going up from the foot (samples 0..n steps): the first dry sample after a wet one.
template<class Wet>
double bedSurface(const Wet& wet, long n, double step, double spacing)
{
    bool wasWet = false;
    for (long i = 0; i <= n; ++i)
    {
        const bool w = wet(double(i) * step);
        if (wasWet && !w) return bisect(wet, double(i - 1) * step, double(i) * step, spacing);
        wasWet = wasWet || w;
    }
    return 0;
}

// Coming down from above the water: the first wet sample.
template<class Wet>
double topSurface(const Wet& wet, long n, double step, double spacing)
{
    for (long i = n - 1; i >= 0; --i)
        if (wet(double(i) * step)) return bisect(wet, double(i) * step, double(i + 1) * step, spacing);
    return 0;
}

}  // namespace

template<int Dim>
std::vector<double> WaterLevel<Dim>::measure(const RunState<Dim>& s)
{
    std::vector<double> heights(this->points().size(), 0.0);
    if (!s.water || s.water->size() == 0) return heights;
    if (!(s.gravity.norm() > 0))
        throw FatalError("constant/g", 0, "entry 'value': gravity is zero, so function object '" + this->name()
                         + "' (waterLevel) has no direction up to measure along");
    const Vector<Dim> up = -s.gravity.normalized();
    const WaterSampler<Dim> sampler(*s.water, s.smoothingLength, s.rho, s.wallSets, std::pow(s.spacing, Dim));
    double top = -1e300;
    for (const auto& x : s.water->position()) top = std::max(top, x.dot(up));
    const double step = 0.25 * s.spacing, support = 2 * s.smoothingLength;
    for (std::size_t k = 0; k < this->points().size(); ++k)
    {
        const Vector<Dim>& foot = this->points()[k];
        const auto wet = [&](double z) { return sampler.wet(foot + z * up) >= 0.5; };
        const long n = long(std::floor((top + support - foot.dot(up)) / step));  // above it all is dry
        heights[k] = top_ ? topSurface(wet, n, step, s.spacing) : bedSurface(wet, n, step, s.spacing);
    }
    return heights;
}

template class WaterLevel<2>;
template class WaterLevel<3>;

addToRunTimeSelectionTable(FunctionObject<2>::Table, "waterLevel", &FunctionObject<2>::Table::construct<WaterLevel<2>>)
addToRunTimeSelectionTable(FunctionObject<3>::Table, "waterLevel", &FunctionObject<3>::Table::construct<WaterLevel<3>>)

}  // namespace sphdem
