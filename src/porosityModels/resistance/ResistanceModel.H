#pragma once
// Resistance of a porous medium to the flow through it, per unit mass of water, in the
// Darcy-Forchheimer form of the unified equation:
//     R = (a + b |u_r|) u_r,    u_r = superficial slip velocity (v_D - eps v_s)
// with a [1/s] and b [1/m] from the porosity eps, the grain size d and the viscosity nu. The
// closures (constant/porosityProperties, resistanceModel <name>; constants in <name>Coeffs):
//     Ergun (1952)             a = alpha (1-eps)^2/eps^3 nu/d^2, b = beta (1-eps)/eps^3 / d,  150, 1.75
//     vanGent (1995)           same form, alpha 1000, beta 1.1, optional beta (1 + 7.5/KC)
//     Engelund (1953)          a = alpha (1-eps)^3/eps^2 nu/d^2, b = beta (1-eps)/eps^3 / d, 780, 1.8
//     Jensen2014               van Gent's form, alpha 500, beta 2.0 (Jensen, Jacobsen & Christensen 2014)
//     none                     a = b = 0
// Where eps = 1 every closure gives zero: clear water. Every closure scales with the grain size as
// a ~ nu/d^2, b ~ 1/d (the transmissive drag relies on it to average them over the water).

#include "dictionary/Dictionary.H"
#include "runTimeSelection/RunTimeSelection.H"

#include <memory>
#include <string>
#include <vector>

namespace sphdem
{

struct ResistanceCoefficients
{
    double a = 0;  // linear (Darcy) [1/s]
    double b = 0;  // quadratic (Forchheimer) [1/m]
};

class ResistanceModel
{
public:
    virtual ~ResistanceModel() = default;
    // Reads resistanceModel from dict and the constants from <name>Coeffs (defaults as above).
    static std::unique_ptr<ResistanceModel> New(const Dictionary& dict);
    static std::vector<std::string> names();

    // Each closure adds itself (its factory reads the porosityProperties dictionary).
    using Table = RunTimeSelectionTable<ResistanceModel, const Dictionary&>;

    virtual std::string name() const = 0;
    virtual ResistanceCoefficients coefficients(double porosity, double diameter, double nu) const = 0;
    virtual std::string describe() const = 0;
};

extern template class RunTimeSelectionTable<ResistanceModel, const Dictionary&>;

}  // namespace sphdem
