#pragma once
// The volume a water particle stands for and the mass of water it carries, in a porous medium of
// porosity eps (1: clear water) for a water density rho0. A particle made on the lattice stands
// for its lattice volume V0 of water and solid (apparent density eps rho0), so it carries the
// pore water eps rho0 V0, and its volume is m / (eps rho0) from then on (doc/porousFlow.md).

#include "ParticleSet.H"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sphdem
{

inline double particleVolume(double mass, double porosity, double rho0) { return mass / (porosity * rho0); }

inline double poreWaterMass(double latticeVolume, double porosity, double rho0) { return porosity * rho0 * latticeVolume; }

// The lattice volume V0 of a water set (it sets dx and h): its spacing^Dim if the set knows its
// spacing (createParticles records it); otherwise the median of its particles' volumes
// m / (eps rho0), V0 where each was made (water made on several lattices, or inside a porous zone
// by setPorosity, before a run has recorded the spacing).
template<int Dim>
double latticeVolume(const ParticleSet<Dim>& water, double rho0)
{
    if (water.spacing() > 0) return std::pow(water.spacing(), Dim);
    const auto& mass = water.template field<scalar>("mass");
    const std::vector<scalar>* eps = water.hasField("porosity") ? &water.template field<scalar>("porosity") : nullptr;
    std::vector<double> volumes(water.size());
    for (std::size_t i = 0; i < water.size(); ++i) volumes[i] = particleVolume(mass[i], eps ? (*eps)[i] : 1.0, rho0);
    if (volumes.empty()) return 0;
    std::nth_element(volumes.begin(), volumes.begin() + long(volumes.size() / 2), volumes.end());
    return volumes[volumes.size() / 2];
}

// The lattice spacing of a water set: its recorded spacing, or latticeVolume's Dim-th root.
template<int Dim>
double latticeSpacing(const ParticleSet<Dim>& water, double rho0)
{
    return water.spacing() > 0 ? water.spacing() : std::pow(latticeVolume(water, rho0), 1.0 / Dim);
}

}  // namespace sphdem
