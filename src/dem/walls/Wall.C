#include "Wall.H"

#include "error/FatalError.H"
#include "runTimeSelection/RunTimeSelection.H"

#include <algorithm>

namespace sphdem
{

template<int Dim>
Wall<Dim>::Wall(std::string name, const Dictionary& dict) : name_(std::move(name))
{
    if (const Dictionary* m = dict.findDict("motion"))
    {
        m->warnUnknownKeys({"velocity", "startTime", "endTime"});
        velocity_ = m->get<Vector<Dim>>("velocity");
        startTime_ = m->getOrDefault<double>("startTime", 0);
        endTime_ = m->getOrDefault<double>("endTime", 1e300);
        if (endTime_ < startTime_)
            throw FatalError(m->file(), m->find("endTime")->line, m->where("endTime") + ": expected endTime >= startTime");
    }
    interaction_ = dict.findDict("grainWall");
}

template<int Dim>
std::vector<std::string> Wall<Dim>::typeNames()
{
    return Table::names();
}

template<int Dim>
std::unique_ptr<Wall<Dim>> Wall<Dim>::New(const std::string& name, const Dictionary& dict,
                                          const std::filesystem::path& caseDir)
{
    if (!dict.found("type"))
        throw FatalError(dict.file(), dict.line(), dict.where("type") + " is missing: expected one of " + listNames(typeNames()));
    return Table::New("wall", dict, "type", name, dict, caseDir);
}

template<int Dim>
Vector<Dim> Wall<Dim>::velocity(double t) const
{
    return t >= startTime_ && t < endTime_ ? velocity_ : Vector<Dim>::Zero();
}

template<int Dim>
Vector<Dim> Wall<Dim>::displacement(double t) const
{
    return velocity_ * std::clamp(t - startTime_, 0.0, endTime_ - startTime_);
}

template<int Dim>
void Wall<Dim>::collect(const std::vector<Vector<Dim>>& x, const std::vector<double>& r, double t, double margin,
                        std::vector<WallContact<Dim>>& out) const
{
    collectAtRest(x, r, displacement(t), margin, out);
}

template class Wall<2>;
template class Wall<3>;
// The one instance of each dimension's table (Wall.H declares them extern).
template class RunTimeSelectionTable<Wall<2>, const std::string&, const Dictionary&, const std::filesystem::path&>;
template class RunTimeSelectionTable<Wall<3>, const std::string&, const Dictionary&, const std::filesystem::path&>;

}  // namespace sphdem
