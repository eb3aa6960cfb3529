#include "Forces.H"

#include "error/FatalError.H"
#include "runTimeSelection/RunTimeSelection.H"

#include <algorithm>
#include <sstream>

namespace sphdem
{

template<int Dim>
Forces<Dim>::Forces(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context)
    : FunctionObject<Dim>(name, dict, context), box_(dict)
{
    sets_ = dict.getOrDefault<std::vector<std::string>>("sets", {});
    demWalls_ = dict.getOrDefault<std::vector<std::string>>("demWalls", {});
}

template<int Dim>
void Forces<Dim>::start(const RunState<Dim>& s)
{
    std::vector<std::string> names;
    for (const ParticleSet<Dim>* w : s.wallSets) names.push_back(w->name());
    const Entry* setsEntry = this->dict().find("sets");
    for (const std::string& set : sets_)
        if (std::find(names.begin(), names.end(), set) == names.end())
            unknownSelection("wall set", set, names, setsEntry->file, setsEntry->line, this->where("sets"));
    selected_.clear();
    for (const ParticleSet<Dim>* w : s.wallSets)
    {
        const bool wanted = sets_.empty() || std::find(sets_.begin(), sets_.end(), w->name()) != sets_.end();
        for (const auto& x : w->position())
            selected_.push_back(wanted && box_.contains(x));
    }
    if (!demWalls_.empty() && !s.grainsOnWall)
        throw FatalError(this->dict().find("demWalls")->file, this->dict().find("demWalls")->line,
                         this->where("demWalls") + ": the case has no grains, so no DEM walls");
    for (const std::string& w : demWalls_)
    {
        try
        {
            s.grainsOnWall(w);
        }
        catch (const FatalError& e)
        {
            throw FatalError(this->dict().find("demWalls")->file, this->dict().find("demWalls")->line,
                             this->where("demWalls") + ": " + e.message());
        }
    }
}

template<int Dim>
std::vector<std::string> Forces<Dim>::describe(const RunState<Dim>&) const
{
    std::ostringstream os;
    os << "on " << std::count(selected_.begin(), selected_.end(), 1) << " wall particles of "
       << (sets_.empty() ? std::string("every wall set") : listNames(sets_));
    os << box_.describe();
    if (!demWalls_.empty()) os << "; grains on DEM walls " << listNames(demWalls_);
    return {os.str(), Dim == 2 ? "[N/m] (per unit depth)" : "[N]"};
}

template<int Dim>
std::vector<std::string> Forces<Dim>::columns(const RunState<Dim>&) const
{
    std::vector<std::string> c;
    for (const char* part : {"pressure", "viscous", "grains", "total"})
        for (int d = 0; d < Dim; ++d) c.push_back(std::string(part) + "_" + this->axisName(d));
    return c;
}

template<int Dim>
std::vector<double> Forces<Dim>::measure(const RunState<Dim>& s)
{
    Vector<Dim> pressure = Vector<Dim>::Zero(), viscous = Vector<Dim>::Zero(), grains = Vector<Dim>::Zero();
    if (s.waterOnWalls)
    {
        const auto& water = s.waterOnWalls();
        for (std::size_t w = 0; w < water.pressure.size() && w < selected_.size(); ++w)
            if (selected_[w]) pressure += water.pressure[w], viscous += water.viscous[w];
    }
    for (const std::string& w : demWalls_) grains += s.grainsOnWall(w);
    std::vector<double> v;
    for (const Vector<Dim>& f : {pressure, viscous, grains, Vector<Dim>(pressure + viscous + grains)})
        for (int d = 0; d < Dim; ++d) v.push_back(f[d]);
    return v;
}

template class Forces<2>;
template class Forces<3>;

addToRunTimeSelectionTable(FunctionObject<2>::Table, "forces", &FunctionObject<2>::Table::construct<Forces<2>>)
addToRunTimeSelectionTable(FunctionObject<3>::Table, "forces", &FunctionObject<3>::Table::construct<Forces<3>>)

}  // namespace sphdem
