#include "Outlets.H"

#include "dictionary/Dictionary.H"
#include "error/FatalError.H"

#include <ostream>
#include <sstream>

namespace sphdem
{

namespace fs = std::filesystem;

template<int Dim>
Outlets<Dim> Outlets<Dim>::read(const fs::path& caseDir)
{
    Outlets outlets;
    const fs::path file = caseDir / "constant" / "openBoundaries";
    if (!fs::exists(file)) return outlets;
    const Dictionary dict = Dictionary::read(file);
    dict.warnUnknownKeys({"FoamFile", "inlets", "outlets"});  // (read with the outlets: always, where there is water)
    const Dictionary* list = dict.findDict("outlets");
    if (!list) return outlets;
    for (const Entry& e : list->entries())
    {
        if (!e.isDict())
            throw FatalError(e.file, e.line, list->where(e.keyword()) + ": expected an outlet dictionary (<name> { geometry { type box; ... } })");
        e.dict().warnUnknownKeys({"geometry"});
        outlets.zones_.push_back({e.keyword(), readShape<Dim>(e.dict().subDict("geometry"), caseDir)});
    }
    return outlets;
}

template<int Dim>
std::size_t Outlets<Dim>::apply(ParticleSet<Dim>& water)
{
    const auto& m = water.template field<scalar>("mass");
    std::vector<char> keep(water.size(), 1);
    std::size_t removed = 0;
    for (Zone& z : zones_) z.removedLast = 0, z.massLast = 0;
    for (std::size_t a = 0; a < water.size(); ++a)
        for (Zone& z : zones_)
            if (z.shape->inside(water.position()[a]))
            {
                keep[a] = 0;
                ++z.removedLast, ++removed;
                z.massLast += m[a];
                break;
            }
    for (Zone& z : zones_) z.massTotal += z.massLast;
    if (removed) water.keep(keep);
    return removed;
}

template<int Dim>
double Outlets<Dim>::massOut() const
{
    double total = 0;
    for (const Zone& z : zones_) total += z.massTotal;
    return total;
}

template<int Dim>
void Outlets<Dim>::report(std::ostream& os) const
{
    os << "Outlets:";
    for (const Zone& z : zones_)
        os << ' ' << z.name << ' ' << z.removedLast << " particles, " << z.massLast << " kg (total " << z.massTotal << " kg)";
    os << '\n';
}

template<int Dim>
std::string Outlets<Dim>::summary() const
{
    std::ostringstream os;
    os << "Outlets (constant/openBoundaries): " << zones_.size() << " zone(s), water inside them leaves the case";
    return os.str();
}

template class Outlets<2>;
template class Outlets<3>;

}  // namespace sphdem
