#pragma once
// How far the pair interactions of a case's particles reach: the width of the ghost layer a
// subdomain needs from its neighbours (doc/parallel.md). Global couplings (floating clusters, an
// inlet's mean inflow, the depth behind the wave speed) are reductions, not ghosts.
//   water and walls: the water's pair list, the search skin (1.1) times the kernel's support,
//                    its support ratio times the water's lattice spacing (system/sphSchemes,
//                    the set's setProperties, or m / rho0 where it records none);
//   grains:          the DEM's pair reach, d_max (1 + neighbourSkin) (constant/demProperties);
//   both:            the coupling length h_c, couplingLength times d_max (constant/couplingProperties).

#include "particleSet/ParticleSet.H"

#include <filesystem>
#include <string>
#include <vector>

namespace sphdem
{

struct InteractionRange
{
    double waterPairs = 0, grainContact = 0, coupling = 0;  // 0: the case has no such interaction
    // waterPairs: the water's search reach (support times search skin)

    double widest() const;
    // "water pairs 0.026 m, grain contacts 0.00385 m, coupling 0.0105 m"
    std::string describe() const;
};

// FatalError naming the file for a grain set without diameters or a missing properties file.
template<int Dim>
InteractionRange interactionRange(const std::filesystem::path& caseDir, const std::string& timeName,
                                  const std::vector<ParticleSet<Dim>>& sets);

extern template InteractionRange interactionRange<2>(const std::filesystem::path&, const std::string&, const std::vector<ParticleSet<2>>&);
extern template InteractionRange interactionRange<3>(const std::filesystem::path&, const std::string&, const std::vector<ParticleSet<3>>&);

}  // namespace sphdem
