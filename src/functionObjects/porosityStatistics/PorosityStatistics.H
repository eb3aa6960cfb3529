#pragma once
// porosityStatistics: the water's porosity as a whole, and how much of the water sits at the
// coupling's porosity floor (constant/couplingProperties minPorosity),
//     porosity { type porosityStatistics; writeControl writeTime; }
// Columns: minPorosity; porousWater, the water particles with eps < 1; meanPorosity over those;
// atFloor, the particles at the floor, and atFloorMassFraction, their share of the water's mass.
// Water at the floor has its volume and drag set by the floor instead of the grains (in pores the
// water particles do not fill, doc/coupling.md), so these two columns say how far a run's results
// depend on it. Without a floor (clear water, a fixed medium of setPorosity) the two
// read nan; water without a porosity field reads eps = 1 throughout.

#include "FunctionObject.H"

namespace sphdem
{

template<int Dim>
class PorosityStatistics : public FunctionObject<Dim>
{
public:
    using FunctionObject<Dim>::FunctionObject;

protected:
    std::vector<std::string> describe(const RunState<Dim>& state) const override;
    std::vector<std::string> columns(const RunState<Dim>& state) const override;
    std::vector<double> measure(const RunState<Dim>& state) override;
};

}  // namespace sphdem
