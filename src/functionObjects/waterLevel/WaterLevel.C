#include "WaterLevel.H"

#include "sampling/WaterSampler.H"

#include "error/FatalError.H"

#include <algorithm>
#include <cmath>

namespace sphdem
{

template<int Dim>
WaterLevel<Dim>::WaterLevel(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context)
    : PointFunctionObject<Dim>(name, dict, context, "locations", "Gauge")
{}

template<int Dim>
std::vector<std::string> WaterLevel<Dim>::describe(const RunState<Dim>& s) const
{
    std::vector<std::string> lines{"height of the free surface above each gauge's foot, against gravity [m]"};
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
        const double range = top + support - foot.dot(up);
        bool wasWet = false;
        for (double z = 0; z <= range; z += step)
        {
            const bool wet = sampler.wet(foot + z * up) >= 0.5;
            if (wet) wasWet = true;
            if (!wasWet || wet) continue;
            double lo = z - step, hi = z;  // wet at lo, dry at hi
            while (hi - lo > 0.01 * s.spacing)
            {
                const double mid = 0.5 * (lo + hi);
                (sampler.wet(foot + mid * up) >= 0.5 ? lo : hi) = mid;
            }
            heights[k] = 0.5 * (lo + hi);
            break;
        }
    }
    return heights;
}

template class WaterLevel<2>;
template class WaterLevel<3>;

addToRunTimeSelectionTable(FunctionObject<2>::Table, "waterLevel", &FunctionObject<2>::Table::construct<WaterLevel<2>>)
addToRunTimeSelectionTable(FunctionObject<3>::Table, "waterLevel", &FunctionObject<3>::Table::construct<WaterLevel<3>>)

}  // namespace sphdem
