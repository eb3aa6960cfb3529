#include "PorosityStatistics.H"

#include "particleSet/PorosityFloor.H"

#include <cmath>
#include <sstream>

namespace sphdem
{

template<int Dim>
std::vector<std::string> PorosityStatistics<Dim>::describe(const RunState<Dim>& s) const
{
    std::ostringstream os;
    if (std::isnan(s.porosityFloor)) os << "no porosity floor (no porosity from grains): atFloor columns nan";
    else os << "porosity floor (couplingProperties minPorosity) " << s.porosityFloor;
    return {os.str()};
}

template<int Dim>
std::vector<std::string> PorosityStatistics<Dim>::columns(const RunState<Dim>&) const
{
    return {"minPorosity", "porousWater", "meanPorosity", "atFloor", "atFloorMassFraction"};
}

template<int Dim>
std::vector<double> PorosityStatistics<Dim>::measure(const RunState<Dim>& s)
{
    const std::size_t n = s.water ? s.water->size() : 0;
    const std::vector<scalar>* eps = n && s.water->hasField("porosity") ? &s.water->template field<scalar>("porosity") : nullptr;
    double lowest = 1, sum = 0;
    std::size_t porous = 0;
    for (std::size_t a = 0; eps && a < n; ++a)
    {
        lowest = std::min(lowest, (*eps)[a]);
        if ((*eps)[a] < 1) ++porous, sum += (*eps)[a];
    }
    std::vector<double> v{n ? lowest : std::nan(""), double(porous), porous ? sum / double(porous) : std::nan("")};
    if (std::isnan(s.porosityFloor) || n == 0)
    {
        v.insert(v.end(), {std::nan(""), std::nan("")});
        return v;
    }
    const PorosityFloorShare share = atPorosityFloor(*s.water, s.porosityFloor);
    v.insert(v.end(), {double(share.count), share.massFraction});
    return v;
}

template class PorosityStatistics<2>;
template class PorosityStatistics<3>;

addToRunTimeSelectionTable(FunctionObject<2>::Table, "porosityStatistics", &FunctionObject<2>::Table::construct<PorosityStatistics<2>>)
addToRunTimeSelectionTable(FunctionObject<3>::Table, "porosityStatistics", &FunctionObject<3>::Table::construct<PorosityStatistics<3>>)

}  // namespace sphdem
