#pragma once
// The water's fields at arbitrary points, by Shepard interpolation with a Wendland C2 kernel of
// the water's smoothing length h (support 2h): at x, over the water particles a within 2h,
//     fill(x) = sum_a V_a W(x - x_a),   f(x) = sum_a V_a f_a W(x - x_a) / fill(x)
// with V_a = m_a / (eps_a rho) the particle's volume. fill is the part of the kernel the water
// occupies: 1 inside the water, 1/2 on a flat free surface, 0 in the air. Exact for linear fields
// wherever the particles lie symmetrically about x (a lattice); the probes and gauges are the
// users of this. Walls cut the kernel too: with the wall particles given (each filling the
// water's lattice volume), wet(x) = fill / (1 - wall fill) is the water's share of the kernel's
// part that is not wall, 1 under water also beside a wall or on the floor.

#include "neighbours/CellList.H"
#include "particleSet/ParticleSet.H"

#include <vector>

namespace sphdem
{

template<int Dim>
struct WaterSample
{
    double fill = 0;  // the part of the kernel the water fills
    double wet = 0;   // its share of the part that is not wall
    double p = 0, porosity = 1;
    Vector<Dim> U = Vector<Dim>::Zero();
};

template<int Dim>
class WaterSampler
{
public:
    WaterSampler(const ParticleSet<Dim>& water, double smoothingLength, double rho,
                 const std::vector<const ParticleSet<Dim>*>& walls = {}, double wallVolume = 0);

    WaterSample<Dim> at(const Vector<Dim>& x) const;
    // The water's share of the kernel at x that is not wall (0 .. 1).
    double wet(const Vector<Dim>& x) const;

private:
    template<class F> void forNear(const Vector<Dim>& x, F&& f) const;

    const ParticleSet<Dim>& water_;
    double h_;
    std::vector<Vector<Dim>> all_;  // the water, then the walls
    std::vector<double> volume_;
    CellList<Dim> cells_;
};

extern template class WaterSampler<2>;
extern template class WaterSampler<3>;

}  // namespace sphdem
