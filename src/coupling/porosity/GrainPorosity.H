#pragma once
// The porosity the grains leave to the water, at each water particle a, from two kernel sums
// with a Wendland C2 kernel of support h_c (the coupling length, 2-3 grain diameters, so that a
// kernel holds tens of grains):
//     s_a = sum_i V_s,i W(x_a - x_i)    the grains' solid volume (V_s a sphere in 3D; in 2D the slab
//                                       sphere one diameter thick, pi d^2/6 per unit depth, so a
//                                       hexagonal pack has eps = 0.395 and not a disk pack's 0.093)
//     w_a = sum_b (m_b / rho) W_ab      the water's own volume (water particles, a included)
// While the water fills only the pores (a run): eps_a = w_a / (w_a + s_a), the water's share of the
// mixture in the kernel. Where a wall or the free surface cuts the kernel, both sums are cut
// alike, so no further Shepard factor is needed; and eps depends on the particles' positions and
// masses only. (Dividing s by the mixture volume sum m/(eps rho) W instead, with eps from the step
// before, is a fixed-point iteration of slope -(1 - eps)/eps: below eps = 0.5 it diverges,
// measured as porosity flipping between steps in a bed of beads at 0.39.)
// On a fresh lattice (createParticles made the water everywhere, grains among it) the water
// fills the mixture: eps_a = 1 - s_a / w_a, with w_a bounded to [1/4, 1] (a splash or a corner is
// not scaled further, a crowded kernel not scaled down). Both are floored at eps_min.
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

    // A run: eps at the water particles, and, if `rate` is given, d eps/dt at each particle's
    // fixed position from the grains' velocities U: the solid fraction s / (w + s) changes as the
    // grains move while the mixture stays full (the water gives way: that is what the continuity
    // the rate enters is solved for), so
    //     d eps/dt = -(ds/dt) / (w_a + s_a) = sum_i V_s,i v_i . grad_a W(x_a - x_i) / (w_a + s_a)
    // (0 where eps is floored), analytic in time: none of the noise of differencing eps.
    void compute(const ParticleSet<Dim>& water, const ParticleSet<Dim>& grains, double rho, std::vector<double>& eps,
                 std::vector<double>* rate = nullptr);
    // A fresh lattice: the water fills the mixture (its masses are scaled by eps afterwards).
    void fromLattice(const ParticleSet<Dim>& water, const ParticleSet<Dim>& grains, double rho, std::vector<double>& eps);
    double couplingLength() const { return couplingLength_; }
    // The pairs of the last sums: each water particle's neighbours within h_c among the water
    // (indices below the water's count) and the grains (the water's count plus the grain's index).
    const PairList& pairs() const { return pairs_; }

private:
    double couplingLength_, minPorosity_;
    void sums(const ParticleSet<Dim>& water, const ParticleSet<Dim>& grains, double rho, bool withRate);

    std::vector<Vector<Dim>> all_;
    std::vector<double> volume_;               // per particle: water (m / rho) or solid volume
    std::vector<double> water_, solid_, solidRate_;  // per water particle: w, s, sum V_s v.grad W
    CellList<Dim> cells_;
    PairList pairs_;
};

extern template class GrainPorosity<2>;
extern template class GrainPorosity<3>;

}  // namespace sphdem
