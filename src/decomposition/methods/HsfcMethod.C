// hsfc: Hilbert space-filling curve. The particles are ordered along a Hilbert curve through
// the domain and the curve is cut into pieces of equal weight: the cheapest to repartition as
// the particles move, the method of the distributed ISPH of Guo et al. (2018). Its subdomains
// are less compact than rcb's (more seam particles).

#include "DecompositionMethod.H"

namespace sphdem
{

namespace
{
class HsfcMethod : public DecompositionMethod
{
public:
    explicit HsfcMethod(const Dictionary& coeffs) { coeffs.refuseMisspeltKeys({}); }
    Parameters zoltanParameters() const override { return {{"LB_METHOD", "HSFC"}}; }
    std::string describe() const override { return "Hilbert space-filling curve"; }
};
}  // namespace

addToRunTimeSelectionTable(DecompositionMethod::Table, "hsfc", &DecompositionMethod::Table::construct<HsfcMethod>)

}  // namespace sphdem
