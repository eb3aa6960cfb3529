#pragma once
// probes: the water's p, U and porosity at fixed points, SPH-interpolated (WaterSampler):
//     probes1 { type probes; fields (p U porosity); probeLocations ((0.1 0.05) (0.3 0.02)); }
// Columns per probe k: p(k), then Ux(k) Uy(k) [Uz(k)], porosity(k), for the fields asked for
// (default all three). A probe whose kernel the water fills less than half of (walls aside: in
// the air, or beyond a splash) reads nan: a value there would be an extrapolation.

#include "sampling/PointFunctionObject.H"

namespace sphdem
{

template<int Dim>
class Probes : public PointFunctionObject<Dim>
{
public:
    Probes(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);

protected:
    std::vector<std::string> columns(const RunState<Dim>& state) const override;
    std::vector<double> measure(const RunState<Dim>& state) override;

private:
    bool p_ = false, U_ = false, porosity_ = false;
};

}  // namespace sphdem
