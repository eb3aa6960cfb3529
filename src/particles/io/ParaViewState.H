#pragma once
// VTK/<case>.py, a ParaView Python state for a run's VTK series, written by isphDem at the start
// of every run: water as point Gaussians coloured by pressure, grains as spheres scaled by their
// diameter (Glyph on d), walls as faint grey points, the time controls on the series' physical
// times, and a 2D view for 2D cases. Open it with `paraview --script=VTK/<case>.py` or
// `pvpython VTK/<case>.py`, or from ParaView's Python shell (Run Script); it finds the .pvd files
// next to itself, so the folder may be moved.

#include "particleSet/ParticleSet.H"

#include <filesystem>
#include <string>
#include <vector>

namespace sphdem
{

struct StateSet
{
    std::string name;
    ParticleKind kind;
};

// Writes <caseDir>/VTK/<case name>.py for these sets; `spacing` sizes the water's points.
void writeParaViewState(const std::filesystem::path& caseDir, const std::vector<StateSet>& sets, int dimension, double spacing);

}  // namespace sphdem
