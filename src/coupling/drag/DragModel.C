#include "DragModel.H"

#include "GrainVolume.H"

#include "error/FatalError.H"
#include "runTimeSelection/RunTimeSelection.H"

#include <algorithm>
#include <cmath>

namespace sphdem
{

namespace
{

// Below this porosity distance from 1 the 1/(1 - eps) of the per-grain laws is evaluated at it:
// the bed laws' numerators vanish there at least as fast, so beta stays finite.
constexpr double dilute = 1e-9;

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

class DiFeliceDrag : public DragModel
{
public:
    DiFeliceDrag(double rho, double nu) : rho_(rho), nu_(nu) {}
    std::string name() const override { return "DiFelice"; }
    double coefficient(const DragInput& in) const override
    {
        const double eps = in.porosity, d = in.diameter, s = in.slipSpeed;
        const double Re = std::max(eps * s * d / nu_, 1e-12);
        const double logRe = 1.5 - std::log10(Re);
        const double chi = 3.7 - 0.65 * std::exp(-0.5 * logRe * logRe);
        // C_D |s| = (0.63 sqrt|s| + 4.8 sqrt(nu/(eps d)))^2: finite as the slip vanishes.
        const double root = 0.63 * std::sqrt(s) + 4.8 * std::sqrt(nu_ / (eps * d));
        return 0.5 * root * root * rho_ * M_PI / 4 * d * d * std::pow(eps, 2 - chi);
    }

private:
    double rho_, nu_;
};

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

class StokesDrag : public DragModel
{
public:
    explicit StokesDrag(double mu) : mu_(mu) {}
    std::string name() const override { return "Stokes"; }
    double coefficient(const DragInput& in) const override { return 3 * M_PI * mu_ * in.diameter; }

private:
    double mu_;
};

}  // namespace

double DragModel::separableCoefficient(const ClosureFactors& f, double rho, double d, double s)
{
    return rho * sphereVolume(d) * (f.linear / (d * d) + f.quadratic * s / d);
}

std::vector<std::string> DragModel::names() { return {"DiFelice", "Gidaspow", "Stokes", "transmissive"}; }

std::unique_ptr<DragModel> DragModel::New(const Dictionary& coupling, const Dictionary* porosity, double rho, double nu)
{
    const std::string name = coupling.get<std::string>("dragModel");
    if (name == "DiFelice") return std::make_unique<DiFeliceDrag>(rho, nu);
    if (name == "Gidaspow") return std::make_unique<GidaspowDrag>(rho, nu);
    if (name == "Stokes") return std::make_unique<StokesDrag>(rho * nu);
    const Entry* e = coupling.find("dragModel");
    if (name == "transmissive")
    {
        if (!porosity)
            throw FatalError(e->file, e->line,
                             "dragModel transmissive takes its resistance from the porous closure, but the case has no "
                             "constant/porosityProperties: add one (resistanceModel Ergun; for beads) or choose "
                             + listNames({"DiFelice", "Gidaspow", "Stokes"}));
        return std::make_unique<TransmissiveDrag>(ResistanceModel::New(*porosity), rho, nu);
    }
    unknownSelection("dragModel", name, names(), e->file, e->line, coupling.where("dragModel"));
}

}  // namespace sphdem
