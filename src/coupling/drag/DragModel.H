#pragma once
// The water's drag on one grain, a sphere of diameter d (also in 2D, where the grains are spheres
// in a slab one diameter thick), in the form the DEM integrates implicitly:
//     F_d = beta (v_f - v_s),   beta >= 0 [kg/s]
// with v_f the intrinsic (pore) water velocity and eps the porosity at the grain. The laws
// (constant/couplingProperties, dragModel <name>; their constants are the published ones):
//     transmissive  the porous closure of constant/porosityProperties acting on the grains (the
//                   source paper's eq. 4): F = eps rho (a + b |u_r|) u_r V_s / (1 - eps),
//                   u_r = eps (v_f - v_s); the water feels exactly the unified equation's
//                   resistance. Dense beds only: Ergun's a vanishes as eps -> 1.
//     DiFelice      Di Felice (1994): F = 1/2 C_D rho pi d^2/4 eps^(2 - chi) |v_f - v_s| (v_f - v_s),
//                   C_D = (0.63 + 4.8/sqrt(Re))^2, chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2),
//                   Re = eps |v_f - v_s| d / nu; valid from a single grain to a packed bed.
//     Gidaspow      Gidaspow (1994): Ergun below eps = 0.8, Wen & Yu above,
//                   C_D = 24/Re (1 + 0.15 Re^0.687) (Re < 1000, else 0.44), Re as Di Felice's.
//     Stokes        3 pi mu d: one grain in still water at Re << 1 (verification).
// The per-grain laws are evaluated at the porosity interpolated at the grain (one virtual call
// per grain). The transmissive drag is the porous closure acting per unit mixture volume, so it
// is evaluated where the water is instead: it separates as
//     beta = rho V_s (A(eps) / d^2 + B(eps) |v_f - v_s| / d)
// (every closure scales as a ~ nu/d^2, b ~ 1/d), and the exchange averages A and B over the water
// around the grain, each particle at its own porosity. At a bed's edge eps varies within h_c and
// A(eps) is convex (Ergun's ~ (1 - eps)/eps), so A at the averaged eps would understate the drag.

#include "dictionary/Dictionary.H"
#include "runTimeSelection/RunTimeSelection.H"
#include "resistance/ResistanceModel.H"

#include <memory>
#include <string>
#include <vector>

namespace sphdem
{

// A separable law's porosity factors A, B (above) at one porosity.
struct ClosureFactors
{
    double linear = 0;     // A [m^2/s]
    double quadratic = 0;  // B [-]
};

struct DragInput
{
    double porosity = 1;   // eps at the grain
    double diameter = 0;   // d [m]
    double slipSpeed = 0;  // |v_f - v_s| [m/s]
};

class DragModel
{
public:
    virtual ~DragModel() = default;
    // dragModel from `coupling`; `porosity` (constant/porosityProperties) is needed by
    // transmissive only and may be null otherwise. rho, nu: the water's.
    static std::unique_ptr<DragModel> New(const Dictionary& coupling, const Dictionary* porosity, double rho, double nu);
    static std::vector<std::string> names();

    // Each law adds itself, with the factory New's arguments are passed to.
    using Table = RunTimeSelectionTable<DragModel, const Dictionary& /*coupling*/, const Dictionary* /*porosity*/,
                                        double /*rho*/, double /*nu*/>;

    virtual std::string name() const = 0;
    virtual double coefficient(const DragInput& in) const = 0;  // beta [kg/s]

    // Separable laws (transmissive) are averaged over the water; the others return false.
    virtual bool separable() const { return false; }
    virtual ClosureFactors factors(double /*porosity*/) const { return {}; }
    // beta from (averaged) factors, for a grain of diameter d at slip speed s.
    static double separableCoefficient(const ClosureFactors& f, double rho, double d, double s);

protected:
    // Below this porosity distance from 1 the 1/(1 - eps) of the per-grain laws is evaluated at it:
    // the bed laws' numerators vanish there at least as fast, so beta stays finite.
    static constexpr double dilute = 1e-9;
};

extern template class RunTimeSelectionTable<DragModel, const Dictionary&, const Dictionary*, double, double>;

}  // namespace sphdem
