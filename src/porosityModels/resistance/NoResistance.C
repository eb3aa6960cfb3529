// resistanceModel none: clear water everywhere.

#include "ResistanceModel.H"

namespace sphdem
{

namespace
{

class NoResistance : public ResistanceModel
{
public:
    std::string name() const override { return "none"; }
    ResistanceCoefficients coefficients(double, double, double) const override { return {}; }
    std::string describe() const override { return "none"; }
};

}  // namespace

addToRunTimeSelectionTable(ResistanceModel::Table, "none", [](const Dictionary&) { return std::make_unique<NoResistance>(); })

}  // namespace sphdem
