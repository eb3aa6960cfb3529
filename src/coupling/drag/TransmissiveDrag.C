// dragModel transmissive: the porous closure of constant/porosityProperties acting on the grains
// (DragModel.H).

#include "DragModel.H"

#include "error/FatalError.H"

#include <algorithm>

namespace sphdem
{

namespace
{

class TransmissiveDrag : public DragModel
{
public:
    TransmissiveDrag(std::unique_ptr<ResistanceModel> closure, double rho, double nu)
        : closure_(std::move(closure)), rho_(rho), nu_(nu)
    {}
    std::string name() const override { return "transmissive"; }
    double coefficient(const DragInput& in) const override
    {
        return separableCoefficient(factors(in.porosity), rho_, in.diameter, in.slipSpeed);
    }
    bool separable() const override { return true; }
    ClosureFactors factors(double porosity) const override
    {
        // F = eps rho (a + b eps |s|) eps s V_s / (1 - eps), s = v_f - v_s, with a and b at d = 1.
        const double eps = std::min(porosity, 1 - dilute);
        const ResistanceCoefficients r = closure_->coefficients(eps, 1.0, nu_);
        return {eps * eps * r.a / (1 - eps), eps * eps * eps * r.b / (1 - eps)};
    }

private:
    std::unique_ptr<ResistanceModel> closure_;
    double rho_, nu_;
};

// The only law that needs constant/porosityProperties: the others are offered in its place.
std::unique_ptr<DragModel> newTransmissive(const Dictionary& coupling, const Dictionary* porosity, double rho, double nu)
{
    if (!porosity)
    {
        std::vector<std::string> others = DragModel::names();
        others.erase(std::find(others.begin(), others.end(), "transmissive"));
        const Entry* e = coupling.find("dragModel");
        throw FatalError(e->file, e->line,
                         "dragModel transmissive takes its resistance from the porous closure, but the case has no "
                         "constant/porosityProperties: add one (resistanceModel Ergun; for beads) or choose "
                         + listNames(others));
    }
    return std::make_unique<TransmissiveDrag>(ResistanceModel::New(*porosity), rho, nu);
}

}  // namespace

addToRunTimeSelectionTable(DragModel::Table, "transmissive", newTransmissive)

}  // namespace sphdem
