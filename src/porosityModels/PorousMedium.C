#include "PorousMedium.H"

#include "error/FatalError.H"
#include "runTimeSelection/RunTimeSelection.H"

#include <sstream>

namespace sphdem
{

namespace fs = std::filesystem;

template<int Dim>
std::unique_ptr<PorousMedium<Dim>> PorousMedium<Dim>::read(const fs::path& caseDir)
{
    const fs::path properties = caseDir / "constant" / "porosityProperties";
    if (!fs::exists(properties)) return nullptr;
    const fs::path field = caseDir / "constant" / "porosityField";
    if (!fs::exists(field))
        throw FatalError(field.string(), 0, "not found: constant/porosityProperties asks for a porous medium; "
                                            "run setPorosity (system/setPorosityDict) to say where it is");
    return std::make_unique<PorousMedium>(Dictionary::read(properties), PorosityField<Dim>::read(field));
}

template<int Dim>
PorousMedium<Dim>::PorousMedium(const Dictionary& d, PorosityField<Dim> field) : field_(std::move(field))
{
    std::vector<std::string> known{"FoamFile", "resistanceModel", "addedMassCoefficient", "effectiveViscosity"};
    for (const std::string& n : ResistanceModel::names()) known.push_back(n + "Coeffs");
    d.warnUnknownKeys(known);
    resistance_ = ResistanceModel::New(d);
    addedMassCoefficient_ = d.getCheckedOrDefault<double>("addedMassCoefficient", 0.34, [](double c) { return c >= 0; },
                                                          "an added-mass coefficient C_A >= 0");
    viscosityByPorosity_ = selectNamedOrDefault<bool>(d, "effectiveViscosity", {{"nu", false}, {"nuByPorosity", true}},
                                                      "effective viscosity", false);
}

template<int Dim>
PorousLocal PorousMedium<Dim>::local(double eps, double d50, double nu) const
{
    PorousLocal l;
    l.porosity = eps;
    l.d50 = d50;
    if (eps >= 1) return l;  // clear water: exactly the Navier-Stokes factors
    l.inertia = 1 + addedMassCoefficient_ * (1 - eps) / eps;
    l.viscosityFactor = viscosityByPorosity_ ? 1 / eps : 1.0;
    l.resistance = resistance_->coefficients(eps, d50, nu);
    return l;
}

template<int Dim>
PorousLocal PorousMedium<Dim>::at(const Vector<Dim>& x, double nu) const
{
    double eps, d;
    field_.at(x, eps, d);
    return local(eps, d, nu);
}

template<int Dim>
std::string PorousMedium<Dim>::describe() const
{
    std::ostringstream os;
    os << "Porous medium: resistance " << resistance_->describe() << ", C_A " << addedMassCoefficient_
       << ", nu_E " << (viscosityByPorosity_ ? "nu/eps" : "nu");
    return os.str();
}

template class PorousMedium<2>;
template class PorousMedium<3>;

}  // namespace sphdem
