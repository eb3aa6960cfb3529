#pragma once
// waterLevel: wave gauges, the free-surface height above given points (the gauges' feet),
// along the vertical (against gravity), as OpenFOAM's interfaceHeight reports it:
//     gauges { type waterLevel; locations ((0.1 0) (0.3 0)); }
// Column per gauge k: height(k) [m]. The surface is where the water's share of the kernel
// (WaterSampler::wet, walls counted as filled) first falls below one half going up from the
// foot: exact on a flat surface of a lattice, and blind to spray above the water. Sampled every
// quarter spacing, then bisected to a hundredth of a spacing. A dry gauge reads 0.

#include "sampling/PointFunctionObject.H"

namespace sphdem
{

template<int Dim>
class WaterLevel : public PointFunctionObject<Dim>
{
public:
    WaterLevel(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);

protected:
    std::vector<std::string> describe(const RunState<Dim>& state) const override;
    std::vector<std::string> columns(const RunState<Dim>& state) const override;
    std::vector<double> measure(const RunState<Dim>& state) override;
};

}  // namespace sphdem
