// rcb: recursive coordinate bisection. Each cut halves the weight of a box by a plane normal to
// its longest side: compact subdomains whose seams are planes, the method Zoltan's users start
// with. rectilinearBlocks keeps every cut through the whole domain (a grid of blocks, as
// OpenFOAM's simple method), averageCuts puts a cut midway between the particles beside it.

#include "DecompositionMethod.H"

namespace sphdem
{

namespace
{
class RcbMethod : public DecompositionMethod
{
public:
    explicit RcbMethod(const Dictionary& coeffs)
    {
        coeffs.refuseMisspeltKeys({"rectilinearBlocks", "averageCuts"});
        rectilinear_ = coeffs.getOrDefault<bool>("rectilinearBlocks", false);
        averageCuts_ = coeffs.getOrDefault<bool>("averageCuts", false);
    }
    Parameters zoltanParameters() const override
    {
        return {{"LB_METHOD", "RCB"}, {"RCB_RECTILINEAR_BLOCKS", zoltanSwitch(rectilinear_)},
                {"AVERAGE_CUTS", zoltanSwitch(averageCuts_)}};
    }
    std::string describe() const override
    {
        return std::string("recursive coordinate bisection") + (rectilinear_ ? ", rectilinear blocks" : "")
               + (averageCuts_ ? ", averaged cuts" : "");
    }

private:
    bool rectilinear_ = false, averageCuts_ = false;
};
}  // namespace

addToRunTimeSelectionTable(DecompositionMethod::Table, "rcb", &DecompositionMethod::Table::construct<RcbMethod>)

}  // namespace sphdem
