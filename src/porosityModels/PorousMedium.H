#pragma once
// A fixed porous medium for the water solver: constant/porosityProperties (the closure and the
// unified equation's constants) and constant/porosityField (where the medium is, from setPorosity).
//     resistanceModel   Ergun;           // Ergun | vanGent | Engelund | Jensen2014 | none
//     ErgunCoeffs       { alpha 150; beta 1.75; }
//     addedMassCoefficient 0.34;         // C_A in c_r = 1 + C_A (1 - eps)/eps
//     effectiveViscosity   nu;           // nu | nuByPorosity (nu_E = nu / eps)
// Local values at a point: eps, d50, c_r, nu_E/nu and the resistance a, b. The water solver sees
// the medium through PorousMediumTerm.

#include "field/PorosityField.H"
#include "particleSet/ParticleSet.H"
#include "resistance/ResistanceModel.H"

#include <filesystem>
#include <memory>

namespace sphdem
{

struct PorousLocal
{
    double porosity = 1, d50 = 0;
    double inertia = 1;           // c_r = 1 + C_A (1 - eps)/eps, the added mass's inertia factor
    double viscosityFactor = 1;   // nu_E / nu
    ResistanceCoefficients resistance;
};

template<int Dim>
class PorousMedium
{
public:
    // Null if the case has no constant/porosityProperties (clear water only).
    static std::unique_ptr<PorousMedium> read(const std::filesystem::path& caseDir);
    PorousMedium(const Dictionary& properties, PorosityField<Dim> field);

    PorousLocal at(const Vector<Dim>& x, double nu) const;
    // The local values for a given porosity and grain size (also for porosity from grains).
    PorousLocal local(double eps, double d50, double nu) const;
    std::string describe() const;


private:
    std::unique_ptr<ResistanceModel> resistance_;
    double addedMassCoefficient_ = 0.34;
    bool viscosityByPorosity_ = false;
    PorosityField<Dim> field_;
};

extern template class PorousMedium<2>;
extern template class PorousMedium<3>;

}  // namespace sphdem
