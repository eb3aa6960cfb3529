#pragma once
// The porosity the grains leave to the water, at each water particle a:
//     eps_a = max(eps_min, 1 - sum_i V_s,i W(x_a - x_i, h_c) / f_a)
// with a Wendland C2 kernel of support h_c (the coupling length, 2-3 grain diameters, so that a
// kernel holds tens of grains), V_s the grain's solid volume (a sphere in 3D; in 2D the slab
// sphere one diameter thick, pi d^2/6 per unit depth, so a hexagonal pack has eps = 0.395 and
// not a disk pack's 0.093), and the Shepard factor
//     f_a = sum_b V_b W_ab   (water particles, V_b = m_b / (eps_b rho) their mixture volume)
// the part of the kernel that the mixture of water and grains fills: where a wall or the free
// surface cuts the kernel, the grains inside count for the mixture's part of it (f is bounded to
// [1/4, 1]: a splash or a corner is not scaled further, a crowded kernel not scaled down).

#include "neighbours/CellList.H"
#include "neighbours/PairList.H"
#include "particleSet/ParticleSet.H"

#include <vector>

namespace sphdem
{

template<int Dim>
class GrainPorosity
{
public:
    GrainPorosity(double couplingLength, double minPorosity);

    // Sets eps at the water particles. `eps` holds the last porosity on entry (1 at the start;
    // it gives the water's mixture volumes of the Shepard factor).
    void compute(const ParticleSet<Dim>& water, const ParticleSet<Dim>& grains, double rho, std::vector<double>& eps);

    double couplingLength() const { return couplingLength_; }

private:
    double couplingLength_, minPorosity_;
    std::vector<Vector<Dim>> all_;
    std::vector<double> volume_, next_;  // per particle: mixture (water) or solid (grain) volume
    CellList<Dim> cells_;
    PairList pairs_;
};

extern template class GrainPorosity<2>;
extern template class GrainPorosity<3>;

}  // namespace sphdem
