#include "Probes.H"

#include "sampling/WaterSampler.H"

#include "error/FatalError.H"
#include "runTimeSelection/RunTimeSelection.H"

#include <cmath>

namespace sphdem
{

template<int Dim>
Probes<Dim>::Probes(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context)
    : PointFunctionObject<Dim>(name, dict, context, "probeLocations", "Probe")
{
    const std::vector<std::string> valid{"U", "p", "porosity"};
    for (const std::string& f : dict.getOrDefault<std::vector<std::string>>("fields", valid))
    {
        if (f == "p") p_ = true;
        else if (f == "U") U_ = true;
        else if (f == "porosity") porosity_ = true;
        else unknownSelection("probe field", f, valid, dict.find("fields")->file, dict.find("fields")->line, dict.where("fields"));
    }
}

template<int Dim>
std::vector<std::string> Probes<Dim>::columns(const RunState<Dim>&) const
{
    std::vector<std::string> c;
    for (std::size_t k = 0; k < this->points().size(); ++k)
    {
        const std::string tag = "(" + std::to_string(k) + ")";
        if (p_) c.push_back("p" + tag);
        if (U_)
            for (int d = 0; d < Dim; ++d) c.push_back(std::string("U") + this->axisName(d) + tag);
        if (porosity_) c.push_back("porosity" + tag);
    }
    return c;
}

template<int Dim>
std::vector<double> Probes<Dim>::measure(const RunState<Dim>& s)
{
    std::vector<double> v;
    if (!s.water) return v;  // no water: every column nan
    const WaterSampler<Dim> sampler(*s.water, s.smoothingLength, s.rho, s.wallSets, std::pow(s.spacing, Dim));
    for (const Vector<Dim>& x : this->points())
    {
        const WaterSample<Dim> w = sampler.at(x);
        const bool wet = w.wet >= 0.5;
        const double nan = std::nan("");
        if (p_) v.push_back(wet ? w.p : nan);
        if (U_)
            for (int d = 0; d < Dim; ++d) v.push_back(wet ? w.U[d] : nan);
        if (porosity_) v.push_back(wet ? w.porosity : nan);
    }
    return v;
}

template class Probes<2>;
template class Probes<3>;

addToRunTimeSelectionTable(FunctionObject<2>::Table, "probes", &FunctionObject<2>::Table::construct<Probes<2>>)
addToRunTimeSelectionTable(FunctionObject<3>::Table, "probes", &FunctionObject<3>::Table::construct<Probes<3>>)

}  // namespace sphdem
