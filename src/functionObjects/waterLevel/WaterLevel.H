#pragma once
// waterLevel: wave gauges, the free-surface height above given points (the gauges' feet),
// along the vertical (against gravity), as OpenFOAM's interfaceHeight reports it:
//     gauges { type waterLevel; locations ((0.1 0) (0.3 0)); mode bed; }
// Column per gauge k: height(k) [m]. The surface is where the water's share of the kernel
// (WaterSampler::wet, walls counted as filled) crosses one half:
//   mode bed (the default): the first crossing going up from the foot, the depth of the water
//            standing on the bed, blind to spray and to a jet above it (what a bed-mounted or
//            pressure gauge sees, and what the dam-break validations read);
//   mode top: the last crossing, the top of the water as an ultrasonic gauge or a video sees it,
//            an overturning jet's upper face too (a single drop does not fill half a kernel).
// Exact on a flat lattice surface. Sampled every quarter spacing, then bisected to a hundredth of
// a spacing. A dry gauge reads 0.

#include "sampling/PointFunctionObject.H"

namespace sphdem
{

template<int Dim>
class WaterLevel : public PointFunctionObject<Dim>
{
public:
    WaterLevel(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);

private:
    bool top_;

protected:
    std::vector<std::string> describe(const RunState<Dim>& state) const override;
    std::vector<std::string> columns(const RunState<Dim>& state) const override;
    std::vector<double> measure(const RunState<Dim>& state) override;
};

}  // namespace sphdem
