// dragModel Stokes: one grain in still water at Re << 1, for verification (DragModel.H).

#include "DragModel.H"

#include <cmath>

namespace sphdem
{

namespace
{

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

addToRunTimeSelectionTable(DragModel::Table, "Stokes",
    [](const Dictionary&, const Dictionary*, double rho, double nu) { return std::make_unique<StokesDrag>(rho * nu); })

}  // namespace sphdem
