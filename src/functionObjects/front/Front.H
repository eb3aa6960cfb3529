#pragma once
// front: how far the water or the grains have got along a direction (a dam break's surge
// front, a collapsing bed's toe):
//     waterFront { type front; set water; direction (1 0); }
//     beadFront  { type front; set grains; direction (1 0); binWidth 0.0054; minCount 3; }
// Columns: front, the far edge of the farthest bin (binWidth along the direction; default two
// water spacings, or two of the largest grain diameters) holding at least minCount (default 3)
// particles, so that a lone drop or a bouncing grain ahead of the front is not taken for it;
// and max, the farthest particle itself. Both are coordinates along the (normalised) direction.
// Optional:
//     massFraction 0.005;   // front: where less than this fraction of the mass lies beyond
//                           // (the particle at that quantile; a deposit's runout), not bins
//     box { min (..); max (..); }  // only the particles inside (a column's top at its wall)

#include "FunctionObject.H"
#include "sampling/SelectionBox.H"

namespace sphdem
{

template<int Dim>
class Front : public FunctionObject<Dim>
{
public:
    Front(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);

protected:
    std::vector<std::string> describe(const RunState<Dim>& state) const override;
    std::vector<std::string> columns(const RunState<Dim>& state) const override { return {"front", "max"}; }
    std::vector<double> measure(const RunState<Dim>& state) override;

private:
    bool grains_ = false;
    Vector<Dim> direction_;
    double binWidth_ = 0;
    label minCount_ = 3;
    double massFraction_ = 0;  // 0: bins
    SelectionBox<Dim> box_;
};

}  // namespace sphdem
