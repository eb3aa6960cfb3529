#include "GrainStatistics.H"

#include <algorithm>
#include <cmath>

namespace sphdem
{

template<int Dim>
std::vector<std::string> GrainStatistics<Dim>::columns(const RunState<Dim>&) const
{
    std::vector<std::string> c{"count"};
    for (int d = 0; d < Dim; ++d) c.push_back(std::string("U") + this->axisName(d));
    c.insert(c.end(), {"maxSpeed", "translationalEnergy", "rotationalEnergy"});
    for (int d = 0; d < Dim; ++d) c.push_back(std::string("centre") + this->axisName(d));
    return c;
}

template<int Dim>
std::vector<double> GrainStatistics<Dim>::measure(const RunState<Dim>& s)
{
    const std::size_t n = s.grains ? s.grains->size() : 0;
    std::vector<double> v{double(n)};
    if (n == 0)
    {
        v.resize(columns(s).size(), std::nan(""));
        return v;
    }
    const auto& m = s.grains->template field<scalar>("mass");
    const auto& u = s.grains->template field<Vector<Dim>>("U");
    Vector<Dim> mean = Vector<Dim>::Zero(), centre = Vector<Dim>::Zero();
    double fastest = 0, energy = 0, mass = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        mean += u[i];
        centre += m[i] * s.grains->position()[i];
        mass += m[i];
        fastest = std::max(fastest, u[i].norm());
        energy += 0.5 * m[i] * u[i].squaredNorm();
    }
    mean /= double(n);
    centre /= mass;
    for (int d = 0; d < Dim; ++d) v.push_back(mean[d]);
    v.insert(v.end(), {fastest, energy, s.grainRotationalEnergy ? s.grainRotationalEnergy() : std::nan("")});
    for (int d = 0; d < Dim; ++d) v.push_back(centre[d]);
    return v;
}

template class GrainStatistics<2>;
template class GrainStatistics<3>;

addToRunTimeSelectionTable(FunctionObject<2>::Table, "grainStatistics", &FunctionObject<2>::Table::construct<GrainStatistics<2>>)
addToRunTimeSelectionTable(FunctionObject<3>::Table, "grainStatistics", &FunctionObject<3>::Table::construct<GrainStatistics<3>>)

}  // namespace sphdem
