#pragma once
// The three ways particles are made from a shape: a fluid lattice, wall layers on the solid side
// of a surface, and a grain pack without overlap. Used by createParticles (through
// ParticleGenerator) and directly by the tests.

#include "Lattice.H"

#include <functional>
#include <random>
#include <vector>

namespace sphdem
{

// Lattice points inside the shape.
template<int Dim>
std::vector<Vector<Dim>> fillShape(const Shape<Dim>& shape, double spacing, const Vector<Dim>& origin, LatticeType type);

// The shape's volume (area in 2D) summed over a square lattice finer than `spacing` (a quarter of
// it, coarser where that would take more than 4e6 points): what a fluid region asks for, against
// what its lattice holds. NaN for an unbounded shape.
template<int Dim>
double sampledVolume(const Shape<Dim>& shape, double spacing);

// Which side of the surface the wall particles go: outside a container (the fluid is inside the
// shape: a tank) or inside a solid (the fluid is outside: an obstacle, a gate, a slope).
enum class WallSide { outside, inside };

template<int Dim>
struct WallPoints
{
    std::vector<Vector<Dim>> position;
    std::vector<Vector<Dim>> normal;  // unit normal of the true surface, pointing into the fluid
    std::vector<double> distance;     // distance to the true surface (> 0)
};

// Lattice points on the solid side within `thickness` of the surface. `keep` may drop points
// (open faces of a tank).
template<int Dim>
WallPoints<Dim> wallLayers(const Shape<Dim>& shape, WallSide side, double thickness, double spacing,
                           const Vector<Dim>& origin, const std::function<bool(const Vector<Dim>&)>& keep = {});

enum class GrainPacking { hexagonal, random };

template<int Dim>
struct GrainPoints
{
    std::vector<Vector<Dim>> position;
    std::vector<double> diameter;
};

// Grains fully inside the shape, no two overlapping. `diameter()` draws a diameter;
// `maxDiameter` bounds every draw. With count > 0 exactly that many grains (the lowest along
// `up` first for the hexagonal pack, whose lattice starts at the region's lower corner), or an
// error saying how many fit. The hexagonal pack's sites lie `pitch` (>= 1) largest diameters
// apart: 1 is close-packed, more a looser pack with the same structure.
template<int Dim>
GrainPoints<Dim> packGrains(const Shape<Dim>& shape, GrainPacking packing, double maxDiameter,
                            const std::function<double(std::mt19937_64&)>& diameter, long count, unsigned seed,
                            const Vector<Dim>& up, double pitch = 1);

}  // namespace sphdem
