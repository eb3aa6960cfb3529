#include "DragModel.H"

#include "particleSet/GrainVolume.H"

namespace sphdem
{

// The one instance of the drag laws' table (DragModel.H declares it extern).
template class RunTimeSelectionTable<DragModel, const Dictionary&, const Dictionary*, double, double>;

double DragModel::separableCoefficient(const ClosureFactors& f, double rho, double d, double s)
{
    return rho * sphereVolume(d) * (f.linear / (d * d) + f.quadratic * s / d);
}

std::vector<std::string> DragModel::names() { return Table::names(); }

std::unique_ptr<DragModel> DragModel::New(const Dictionary& coupling, const Dictionary* porosity, double rho, double nu)
{
    return Table::New("dragModel", coupling, "dragModel", coupling, porosity, rho, nu);
}

}  // namespace sphdem
