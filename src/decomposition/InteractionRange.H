#pragma once
// How far the interactions of a case's particles reach: the width of the ghost layer a subdomain
// needs from its neighbours (doc/parallel.md).
//   water and walls: the kernel's support, its support ratio times the water's lattice spacing
//                    (system/sphSchemes, the set's setProperties);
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
    double kernelSupport = 0, grainContact = 0, coupling = 0;  // 0: the case has no such interaction

    double widest() const;
    // "kernel support 0.026 m, grain contacts 0.00385 m, coupling 0.0105 m"
    std::string describe() const;
};

template<int Dim>
InteractionRange interactionRange(const std::filesystem::path& caseDir, const std::vector<ParticleSet<Dim>>& sets);

extern template InteractionRange interactionRange<2>(const std::filesystem::path&, const std::vector<ParticleSet<2>>&);
extern template InteractionRange interactionRange<3>(const std::filesystem::path&, const std::vector<ParticleSet<3>>&);

}  // namespace sphdem
