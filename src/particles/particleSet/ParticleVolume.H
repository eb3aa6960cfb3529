#pragma once
// The volume a water particle stands for: its constant mass of water m fills only the fraction
// eps of it in a porous zone, V = m / (eps rho0) (the particles move with the pore velocity and
// carry the apparent density eps rho0).

namespace sphdem
{

inline double particleVolume(double mass, double porosity, double rho0) { return mass / (porosity * rho0); }

}  // namespace sphdem
