// dragModel Gidaspow: Gidaspow (1994), Ergun in dense beds and Wen & Yu in dilute ones (DragModel.H).

#include "DragModel.H"
#include "particleSet/GrainVolume.H"

#include <algorithm>
#include <cmath>

namespace sphdem
{

namespace
{

class GidaspowDrag : public DragModel
{
public:
    GidaspowDrag(double rho, double nu) : rho_(rho), nu_(nu) {}
    std::string name() const override { return "Gidaspow"; }
    double coefficient(const DragInput& in) const override
    {
        const double eps = std::min(in.porosity, 1 - dilute), d = in.diameter, s = in.slipSpeed, mu = rho_ * nu_;
        const double Vs = sphereVolume(d);
        if (eps <= 0.8)  // Ergun, per unit mixture volume, over the grains in it
            return (150 * (1 - eps) * (1 - eps) * mu / (eps * d * d) + 1.75 * (1 - eps) * rho_ * s / d) * Vs / (1 - eps);
        // Wen & Yu: 3/4 C_D eps rho |s| eps^-2.65 V_s / d with C_D |s| finite as the slip vanishes.
        const double Re = eps * s * d / nu_;
        const double dragTimesSlip = Re < 1000 ? 24 * nu_ / (eps * d) * (1 + 0.15 * std::pow(Re, 0.687)) : 0.44 * s;
        return 0.75 * dragTimesSlip * eps * rho_ * std::pow(eps, -2.65) * Vs / d;
    }

private:
    double rho_, nu_;
};

}  // namespace

addToRunTimeSelectionTable(DragModel::Table, "Gidaspow",
    [](const Dictionary&, const Dictionary*, double rho, double nu) { return std::make_unique<GidaspowDrag>(rho, nu); })

}  // namespace sphdem
