// dragModel DiFelice: Di Felice (1994), from a single grain to a packed bed (DragModel.H).

#include "DragModel.H"

#include <algorithm>
#include <cmath>

namespace sphdem
{

namespace
{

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

}  // namespace

addToRunTimeSelectionTable(DragModel::Table, "DiFelice",
    [](const Dictionary&, const Dictionary*, double rho, double nu) { return std::make_unique<DiFeliceDrag>(rho, nu); })

}  // namespace sphdem
