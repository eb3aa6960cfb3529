#pragma once
// The forces between the water and the grains, both ways, with a Wendland C2 kernel of support
// h_c (the coupling length). At each grain i, over the water particles a within h_c
// (V_a = m_a / (eps_a rho) their mixture volume, S_i = sum_a V_a W_ia) and the wall particles w
// (volume V_w, the water's lattice volume):
//     wetted fraction   theta_i = min(1, S_i / (1 - sum_w V_w W_iw))
//                       (the water's share of the kernel's part that is not wall: a grain on the
//                       floor or at a side wall under water is fully wetted, one at the surface
//                       beside a wall half)
//     water velocity    u_i     = sum_a V_a u_a W_ia / S_i
//     porosity          eps_i   = sum_a V_a eps_a W_ia / S_i
//                       (the per-grain laws' porosity; the transmissive drag averages its closure
//                       factors A(eps_a), B(eps_a) the same way instead, see DragModel.H)
//     pressure gradient grad p_i from a linear least-squares fit of p over those particles,
//                       weighted by V_a W_ia (exact for linear fields, also where the free surface
//                       cuts the kernel and the grain lies outside the water)
// and the loads the DEM integrates: force -theta V_s grad p (buoyancy and seepage pressure; or,
// instead, Archimedes' -theta rho V_s g), drag theta beta(eps_i, d_i, |u_i - v_i|) (u_i - v_i),
// implicit in each DEM sub-step. A grain out of the water (theta = 0) feels nothing; half out,
// about half. The reaction -F_i of the drag is spread over the same water particles with the
// Shepard-normalised weights V_a W_ia / S_i, so sum_a f_a = -sum_i F_i to round-off.

#include "drag/DragModel.H"
#include "neighbours/CellList.H"
#include "neighbours/PairList.H"
#include "particleSet/ParticleSet.H"
#include "solver/DemSolver.H"

#include <vector>

namespace sphdem
{

// Which pressure force the grains get (CouplingSettings refuses both at once).
template<int Dim>
struct PressureForces
{
    bool pressureGradient = true;                 // -theta V_s grad p
    bool buoyancy = false;                        // -theta rho V_s g, Archimedes in still water
    Vector<Dim> gravity = Vector<Dim>::Zero();
    // A periodic flow's mean pressure gradient, which the water's pressure field does not hold.
    Vector<Dim> meanPressureGradient = Vector<Dim>::Zero();
};

template<int Dim>
class GrainFluidExchange
{
public:
    GrainFluidExchange(double couplingLength, const DragModel& drag, double rho, PressureForces<Dim> forces = {});

    // The wall particles (static) and the volume each fills; none by default.
    void setWalls(const ParticleSet<Dim>* walls, double volume);

    // Interpolates the water at the grains and fills the DEM's loads (force, dragCoefficient,
    // fluidVelocity); keeps the weights for spreadReaction. `waterPairs`, if given, are the
    // pairs GrainPorosity found at these positions within the same h_c (water -> water and
    // grains): the grains' water neighbours are read off them instead of searched again.
    void interpolate(const ParticleSet<Dim>& water, const ParticleSet<Dim>& grains, GrainLoads<Dim>& loads,
                     const PairList* waterPairs = nullptr);

    // Force per unit water mass on each water particle [m/s^2] from the grains' drag
    // (loads.meanDrag after the DEM advance), added to `acceleration`. Returns the fastest rate
    // at which that reaction relaxes a water particle's velocity, max_a sum_i w_ia beta_i / m_a
    // [1/s]: the reaction is explicit on the water, so its step must stay below about 1 / rate.
    double spreadReaction(const ParticleSet<Dim>& water, const GrainLoads<Dim>& loads,
                          std::vector<Vector<Dim>>& acceleration);

    const std::vector<double>& wettedFraction() const { return wetted_; }
    const std::vector<double>& porosityAtGrains() const { return porosity_; }

private:
    // The water about one grain: S_i and the Shepard averages (see above).
    struct WaterAverage
    {
        double S = 0, porosity = 0;
        Vector<Dim> velocity = Vector<Dim>::Zero();
        ClosureFactors closure;  // a separable drag's factors
    };

    // pairs_: each grain's water within h_c (read off `waterPairs` if given); weights_ sized to them.
    void findWaterNeighbours(const ParticleSet<Dim>& water, const ParticleSet<Dim>& grains, const PairList* waterPairs);
    // volume_ and factors_ of the water (porosity `eps`, none: clear).
    void prepareWater(const ParticleSet<Dim>& water, const std::vector<scalar>* eps);
    // Grain i's weights V_a W_ia / S_i into weights_, and the water's averages there (S = 0: none).
    template<class Kernel>
    WaterAverage averageWater(const Kernel& kernel, std::size_t i, const Vector<Dim>& xi, const std::vector<Vector<Dim>>& xw,
                              const std::vector<Vector<Dim>>& u, const std::vector<scalar>* eps);
    // grad p at grain i from its weights, or zero where the water about it is nearly one-dimensional.
    Vector<Dim> pressureGradient(std::size_t i, const Vector<Dim>& xi, const std::vector<Vector<Dim>>& xw,
                                 const std::vector<scalar>& p) const;
    // sum_w V_w W(x - x_w) over the walls within h_c.
    template<class Kernel> double wallFill(const Kernel& kernel, const Vector<Dim>& x) const;

    double couplingLength_, rho_;
    const DragModel& drag_;
    PressureForces<Dim> forces_;
    std::vector<double> volume_;     // the water's mixture volumes m / (eps rho)
    std::vector<ClosureFactors> factors_;  // a separable drag's factors at each water particle
    std::vector<Vector<Dim>> walls_;
    double wallVolume_ = 0;
    CellList<Dim> cells_, wallCells_;  // of the water (each step, unless given its pairs), of the walls (once)
    PairList pairs_;                 // grains -> water
    std::vector<double> wetted_, porosity_;
    std::vector<double> weights_;    // per grain-water pair: V_a W_ia / S_i
    std::vector<double> thickness_;  // 2D: the slab thickness d of each grain (1 in 3D)
    std::vector<double> dragRate_;   // per water particle: sum_i w_ia beta_i / m_a
};

extern template class GrainFluidExchange<2>;
extern template class GrainFluidExchange<3>;

}  // namespace sphdem
