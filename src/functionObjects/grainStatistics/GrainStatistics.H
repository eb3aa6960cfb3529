#pragma once
// grainStatistics: the grains as a whole,
//     grains { type grainStatistics; writeControl timeStep; writeInterval 10; }
// Columns: count; the mean velocity Ux Uy [Uz] [m/s] (the plain average over the grains);
// maxSpeed [m/s]; the translational and
// rotational kinetic energy [J] of the grains as simulated (in 2D the spheres of the slab, not
// per unit depth); the centre of mass x y [z] [m]. A grain-free step reads count 0 and nan.

#include "FunctionObject.H"

namespace sphdem
{

template<int Dim>
class GrainStatistics : public FunctionObject<Dim>
{
public:
    using FunctionObject<Dim>::FunctionObject;

protected:
    std::vector<std::string> columns(const RunState<Dim>& state) const override;
    std::vector<double> measure(const RunState<Dim>& state) override;
};

}  // namespace sphdem
