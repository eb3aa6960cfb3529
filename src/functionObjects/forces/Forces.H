#pragma once
// forces: the force on a wall from the water (pressure and viscous) and from the grains
// (contacts), the quantity wanted on a caisson, a gate or a tank wall:
//     caisson
//     {
//         type     forces;
//         sets     (caisson);                      // wall sets (default: every wall set)
//         box      { min (0.30 0); max (0.35 0.2); }  // optional: only wall particles inside
//         demWalls (caisson);                      // optional: constant/demProperties walls
//     }
// Columns: pressure, viscous (the water's, IsphSolver::wallForces: the reaction of the pair
// terms the water felt from those wall particles; with pressureGradient corrected an estimate,
// -5.3% on the hydrostatic tank's side wall against -1.3% with the default), grains (the contact forces on the DEM walls,
// averaged over the step's sub-steps), total; each as x y [z] components [N; 2D N/m].
// A wall made from an STL surface is a wall set of its own in createParticlesDict, or is picked
// out of one by `box`.

#include "FunctionObject.H"
#include "sampling/SelectionBox.H"

namespace sphdem
{

template<int Dim>
class Forces : public FunctionObject<Dim>
{
public:
    Forces(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);

    void start(const RunState<Dim>& state) override;

protected:
    std::vector<std::string> describe(const RunState<Dim>& state) const override;
    std::vector<std::string> columns(const RunState<Dim>& state) const override;
    std::vector<double> measure(const RunState<Dim>& state) override;

private:
    std::vector<std::string> sets_, demWalls_;
    SelectionBox<Dim> box_;
    std::vector<char> selected_;  // per particle of the joined walls
};

}  // namespace sphdem
