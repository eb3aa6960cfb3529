#pragma once
// The volume a water particle stands for and the mass of water it carries, in a porous medium of
// porosity eps (1: clear water) for a water density rho0. A particle made on the lattice stands
// for its lattice volume V0 of water and solid (apparent density eps rho0), so it carries the
// pore water eps rho0 V0, and its volume is m / (eps rho0) from then on (doc/porousFlow.md).

namespace sphdem
{

inline double particleVolume(double mass, double porosity, double rho0) { return mass / (porosity * rho0); }

inline double poreWaterMass(double latticeVolume, double porosity, double rho0) { return porosity * rho0 * latticeVolume; }

}  // namespace sphdem
