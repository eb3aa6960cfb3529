#include "PlaneWall.H"

#include "error/FatalError.H"

#include <sstream>

namespace sphdem
{

template<int Dim>
PlaneWall<Dim>::PlaneWall(const std::string& name, const Dictionary& dict) : Wall<Dim>(name, dict)
{
    dict.warnUnknownKeys({"type", "point", "normal", "motion", "grainWall"});
    point_ = dict.get<Vector<Dim>>("point");
    normal_ = dict.get<Vector<Dim>>("normal");
    if (normal_.norm() == 0)
        throw FatalError(dict.file(), dict.find("normal")->line, dict.where("normal") + ": expected a non-zero normal");
    normal_.normalize();
}

template<int Dim>
std::string PlaneWall<Dim>::describe() const
{
    std::ostringstream os;
    os << "plane through (" << point_.transpose() << ") facing (" << normal_.transpose() << ")";
    return os.str();
}

template<int Dim>
void PlaneWall<Dim>::collectAtRest(const std::vector<Vector<Dim>>& x, const std::vector<double>& r,
                                   const Vector<Dim>& shift, double margin, std::vector<WallContact<Dim>>& out) const
{
    const Vector<Dim> p = point_ + shift;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        const double overlap = r[i] - (x[i] - p).dot(normal_);
        if (overlap > -margin) out.push_back({unsigned(i), 0, -normal_, overlap});
    }
}

template class PlaneWall<2>;
template class PlaneWall<3>;

addToRunTimeSelectionTable(Wall<2>::Table, "plane", &Wall<2>::constructWithoutCase<PlaneWall<2>>)
addToRunTimeSelectionTable(Wall<3>::Table, "plane", &Wall<3>::constructWithoutCase<PlaneWall<3>>)

}  // namespace sphdem
