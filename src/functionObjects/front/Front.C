#include "Front.H"

#include "error/FatalError.H"
#include "runTimeSelection/RunTimeSelection.H"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace sphdem
{

template<int Dim>
Front<Dim>::Front(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context)
    : FunctionObject<Dim>(name, dict, context), box_(dict)
{
    grains_ = selectNamed<bool>(dict, "set", {{"water", false}, {"grains", true}}, "front set");
    direction_ = dict.getChecked<Vector<Dim>>("direction", [](const Vector<Dim>& d) { return d.norm() > 0; }, "a non-zero direction vector");
    direction_.normalize();
    binWidth_ = dict.getCheckedOrDefault<double>("binWidth", 0.0, [](double w) { return w > 0; }, "a bin width > 0 [m]");
    minCount_ = dict.getCheckedOrDefault<label>("minCount", 3, [](label n) { return n >= 1; }, "a particle count >= 1");
    massFraction_ = dict.getCheckedOrDefault<double>("massFraction", 0.0, [](double f) { return f > 0 && f < 1; }, "a fraction in (0, 1)");
}

template<int Dim>
std::vector<std::string> Front<Dim>::describe(const RunState<Dim>&) const
{
    std::ostringstream os;
    os << (grains_ ? "grain" : "water") << " front along (" << direction_.transpose() << ")" << box_.describe() << ": ";
    if (massFraction_ > 0) os << "where " << massFraction_ << " of the mass lies beyond";
    else os << "farthest bin holding >= " << minCount_ << " particles";
    os << ", and the farthest particle [m]";
    return {os.str()};
}

template<int Dim>
std::vector<double> Front<Dim>::measure(const RunState<Dim>& s)
{
    const ParticleSet<Dim>* set = grains_ ? s.grains : s.water;
    if (!set || set->size() == 0) return {std::nan(""), std::nan("")};
    double width = binWidth_;
    if (!(width > 0))
    {
        if (!grains_) width = 2 * s.spacing;
        else
        {
            const auto& d = set->template field<scalar>("d");
            width = 2 * *std::max_element(d.begin(), d.end());
        }
    }
    const std::vector<scalar>* m = massFraction_ > 0 ? &set->template field<scalar>("mass") : nullptr;
    std::vector<std::pair<double, double>> along;  // (coordinate, mass) of the selected particles
    for (std::size_t a = 0; a < set->size(); ++a)
        if (box_.contains(set->position()[a])) along.emplace_back(set->position()[a].dot(direction_), m ? (*m)[a] : 1.0);
    if (along.empty()) return {std::nan(""), std::nan("")};
    double farthest = -1e300;
    for (const auto& [x, mass] : along) farthest = std::max(farthest, x);
    double front = std::nan("");
    if (massFraction_ > 0)
    {
        // The first particle, going along the direction, with at least 1 - f of the mass behind or at it.
        std::sort(along.begin(), along.end());
        double total = 0, behind = 0;
        for (const auto& [x, mass] : along) total += mass;
        for (const auto& [x, mass] : along)
            if ((behind += mass) >= (1 - massFraction_) * total)
            {
                front = x;
                break;
            }
        return {front, farthest};
    }
    std::map<long, label> counts;
    for (const auto& [x, mass] : along) ++counts[long(std::floor(x / width))];
    for (auto it = counts.rbegin(); it != counts.rend(); ++it)
        if (it->second >= minCount_)
        {
            front = double(it->first + 1) * width;
            break;
        }
    return {front, farthest};
}

template class Front<2>;
template class Front<3>;

addToRunTimeSelectionTable(FunctionObject<2>::Table, "front", &FunctionObject<2>::Table::construct<Front<2>>)
addToRunTimeSelectionTable(FunctionObject<3>::Table, "front", &FunctionObject<3>::Table::construct<Front<3>>)

}  // namespace sphdem
