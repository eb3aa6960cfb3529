#pragma once
// Regular point lattices for particle generation. Points sit at origin + (i + 1/2) spacing, so a
// box whose faces lie on lattice planes holds exactly (L/spacing)^Dim points and wall particles
// continue the fluid lattice across the wall: together they give full kernel support.

#include "geometry/Shape.H"

#include <vector>

namespace sphdem
{

enum class LatticeType { square, hexagonal };

// Lattice points inside `box` (hexagonal: 2D rows spacing*sqrt(3)/2 apart, every other row
// shifted by half a spacing; in 3D a face-centred cubic lattice with nearest distance `spacing`).
template<int Dim>
std::vector<Vector<Dim>> latticePoints(const BoundBox<Dim>& box, double spacing, const Vector<Dim>& origin,
                                       LatticeType type);

// The volume (area in 2D) each lattice point stands for.
template<int Dim>
double latticeCellVolume(double spacing, LatticeType type);

extern template std::vector<Vector<2>> latticePoints<2>(const BoundBox<2>&, double, const Vector<2>&, LatticeType);
extern template std::vector<Vector<3>> latticePoints<3>(const BoundBox<3>&, double, const Vector<3>&, LatticeType);
extern template double latticeCellVolume<2>(double, LatticeType);
extern template double latticeCellVolume<3>(double, LatticeType);

}  // namespace sphdem
