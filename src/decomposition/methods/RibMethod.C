// rib: recursive inertial bisection. As rcb, but each cut is normal to the principal axis of the
// particles' inertia rather than to a coordinate axis: fewer seam particles for a slanted body
// of water (a sloping mound, a tilted column).

#include "DecompositionMethod.H"

namespace sphdem
{

namespace
{
class RibMethod : public DecompositionMethod
{
public:
    explicit RibMethod(const Dictionary& coeffs)
    {
        coeffs.refuseMisspeltKeys({"averageCuts"});
        averageCuts_ = coeffs.getOrDefault<bool>("averageCuts", false);
    }
    Parameters zoltanParameters() const override
    {
        return {{"LB_METHOD", "RIB"}, {"AVERAGE_CUTS", zoltanSwitch(averageCuts_)}};
    }
    std::string describe() const override
    {
        return std::string("recursive inertial bisection") + (averageCuts_ ? ", averaged cuts" : "");
    }

private:
    bool averageCuts_ = false;
};
}  // namespace

addToRunTimeSelectionTable(DecompositionMethod::Table, "rib", &DecompositionMethod::Table::construct<RibMethod>)

}  // namespace sphdem
