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
    : FunctionObject<Dim>(name, dict, context)
{
    grains_ = selectNamed<bool>(dict, "set", {{"water", false}, {"grains", true}}, "front set");
    direction_ = dict.getChecked<Vector<Dim>>("direction", [](const Vector<Dim>& d) { return d.norm() > 0; }, "a non-zero direction vector");
    direction_.normalize();
    binWidth_ = dict.getCheckedOrDefault<double>("binWidth", 0.0, [](double w) { return w > 0; }, "a bin width > 0 [m]");
    minCount_ = dict.getCheckedOrDefault<label>("minCount", 3, [](label n) { return n >= 1; }, "a particle count >= 1");
}

template<int Dim>
std::vector<std::string> Front<Dim>::describe(const RunState<Dim>&) const
{
    std::ostringstream os;
    os << (grains_ ? "grain" : "water") << " front along (" << direction_.transpose() << "): farthest bin holding >= "
       << minCount_ << " particles, and the farthest particle [m]";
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
    std::map<long, label> counts;
    double farthest = -1e300;
    for (const auto& x : set->position())
    {
        const double along = x.dot(direction_);
        farthest = std::max(farthest, along);
        ++counts[long(std::floor(along / width))];
    }
    double front = std::nan("");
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

}  // namespace sphdem
