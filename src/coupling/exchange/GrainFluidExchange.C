#include "GrainFluidExchange.H"

#include "particleSet/GrainVolume.H"
#include "particleSet/ParticleVolume.H"
#include "kernels/Kernels.H"
#include "solver/GrainPairs.H"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace sphdem
{

template<int Dim>
GrainFluidExchange<Dim>::GrainFluidExchange(double couplingLength, const DragModel& drag, double rho, PressureForces<Dim> forces)
    : couplingLength_(couplingLength), rho_(rho), drag_(drag), forces_(forces)
{}

template<int Dim>
void GrainFluidExchange<Dim>::setWalls(const ParticleSet<Dim>* walls, double volume)
{
    // The walls do not move: their cells are built once.
    walls_ = walls ? walls->position() : std::vector<Vector<Dim>>();
    wallVolume_ = volume;
    if (!walls_.empty()) wallCells_.build(walls_, couplingLength_, enclosingDomain(walls_, couplingLength_));
}

template<int Dim>
template<class Kernel>
double GrainFluidExchange<Dim>::wallFill(const Kernel& kernel, const Vector<Dim>& x) const
{
    if (walls_.empty()) return 0;
    // The cell list clamps a query from beyond its box into the edge cells, and the distance
    // test keeps the sum exact there.
    double fill = 0;
    wallCells_.forNeighbourCells(wallCells_.cellCoordinates(x), [&](long cell) {
        for (unsigned k = wallCells_.cellStart()[std::size_t(cell)]; k < wallCells_.cellStart()[std::size_t(cell) + 1]; ++k)
        {
            const double r = (x - walls_[wallCells_.particles()[k]]).norm();
            if (r < couplingLength_) fill += wallVolume_ * kernel.W(r);
        }
    });
    return fill;
}

template<int Dim>
void GrainFluidExchange<Dim>::findWaterNeighbours(const ParticleSet<Dim>& water, const ParticleSet<Dim>& grains,
                                                  const PairList* waterPairs)
{
    // Grains query the water within h_c. The cells span the water; grains beyond it find no
    // neighbours (the list clamps queries, and the distance test keeps the pairs exact).
    const auto& xw = water.position();
    if (waterPairs)
        transposePairs(*waterPairs, water.size(), grains.size(), pairs_);
    else
    {
        cells_.build(xw, couplingLength_, enclosingDomain(xw, couplingLength_));
        buildPairList(grains.position(), xw, cells_, couplingLength_, false, pairs_);
    }
    weights_.assign(pairs_.nPairs(), 0.0);
}

template<int Dim>
void GrainFluidExchange<Dim>::prepareWater(const ParticleSet<Dim>& water, const std::vector<scalar>* eps)
{
    // Once per water particle, not once per pair: its mixture volume and a separable drag's factors.
    const auto& m = water.template field<scalar>("mass");
    const std::size_t nf = water.size();
    volume_.resize(nf);
    for (std::size_t a = 0; a < nf; ++a) volume_[a] = particleVolume(m[a], eps ? (*eps)[a] : 1.0, rho_);
    factors_.resize(drag_.separable() ? nf : 0);
    for (std::size_t a = 0; a < factors_.size(); ++a) factors_[a] = drag_.factors(eps ? (*eps)[a] : 1.0);
}

template<int Dim>
template<class Kernel>
typename GrainFluidExchange<Dim>::WaterAverage GrainFluidExchange<Dim>::averageWater(
    const Kernel& kernel, std::size_t i, const Vector<Dim>& xi, const std::vector<Vector<Dim>>& xw,
    const std::vector<Vector<Dim>>& u, const std::vector<scalar>* eps)
{
    WaterAverage avg;
    const bool separable = !factors_.empty();
    for (std::size_t q = pairs_.begin(i); q < pairs_.end(i); ++q)
    {
        const std::size_t a = pairs_.neighbours[q];
        const double w = volume_[a] * kernel.W((xi - xw[a]).norm());
        weights_[q] = w;
        avg.S += w;
        avg.velocity += w * u[a];
        avg.porosity += w * (eps ? (*eps)[a] : 1.0);
        if (separable) avg.closure.linear += w * factors_[a].linear, avg.closure.quadratic += w * factors_[a].quadratic;
    }
    if (avg.S <= 0) return avg;
    const double S = avg.S;
    avg.velocity /= S, avg.porosity /= S, avg.closure.linear /= S, avg.closure.quadratic /= S;
    for (std::size_t q = pairs_.begin(i); q < pairs_.end(i); ++q) weights_[q] /= S;
    return avg;
}

template<int Dim>
Vector<Dim> GrainFluidExchange<Dim>::pressureGradient(std::size_t i, const Vector<Dim>& xi, const std::vector<Vector<Dim>>& xw,
                                                      const std::vector<scalar>& p) const
{
    // A weighted linear least-squares fit p ~ p0 + G.(x_a - x_i): exact for a linear field
    // whatever part of the kernel the water fills (at the surface the grain lies outside the
    // water, where an SPH difference from an interpolated p0 is not).
    // The normal equations' moments sum w, sum w r, sum w r r^T (its upper triangle: it is
    // symmetric), sum w p and sum w p r, each summed once: built as full outer products, this
    // loop over every grain's tens of water neighbours was a tenth of the gate collapse's run.
    double w0 = 0, p0 = 0;
    Vector<Dim> w1 = Vector<Dim>::Zero(), p1 = Vector<Dim>::Zero();
    Tensor<Dim> w2 = Tensor<Dim>::Zero();
    for (std::size_t q = pairs_.begin(i); q < pairs_.end(i); ++q)
    {
        const std::size_t a = pairs_.neighbours[q];
        const double w = weights_[q], wp = w * p[a];
        const Vector<Dim> r = xw[a] - xi, wr = w * r;
        w0 += w, p0 += wp;
        w1 += wr, p1 += wp * r;
        for (int k = 0; k < Dim; ++k)
            for (int l = k; l < Dim; ++l) w2(k, l) += wr(k) * r(l);
    }
    Eigen::Matrix<double, Dim + 1, Dim + 1> normal;
    Eigen::Matrix<double, Dim + 1, 1> rhs;
    normal(0, 0) = w0;
    normal.template topRightCorner<1, Dim>() = w1.transpose();
    normal.template bottomLeftCorner<Dim, 1>() = w1;
    normal.template bottomRightCorner<Dim, Dim>() = w2.template selfadjointView<Eigen::Upper>();
    rhs << p0, p1;
    // The spread of the water about its centroid in the kernel: nearly one-dimensional (a grain
    // beside a thin jet of water) gives no reliable gradient, and no pressure force.
    const Tensor<Dim> spread = normal.template bottomRightCorner<Dim, Dim>() - normal.template bottomLeftCorner<Dim, 1>() * normal.template topRightCorner<1, Dim>();
    Eigen::SelfAdjointEigenSolver<Tensor<Dim>> shape;
    shape.computeDirect(spread, Eigen::EigenvaluesOnly);  // closed form for 2x2 and 3x3: no iterations
    const bool wellShaped = shape.eigenvalues()(0) > 0.1 * shape.eigenvalues()(Dim - 1);
    return wellShaped ? Vector<Dim>(normal.ldlt().solve(rhs).template tail<Dim>()) : Vector<Dim>::Zero();
}

template<int Dim>
void GrainFluidExchange<Dim>::interpolate(const ParticleSet<Dim>& water, const ParticleSet<Dim>& grains, GrainLoads<Dim>& loads,
                                         const PairList* waterPairs)
{
    const std::size_t nf = water.size(), ng = grains.size();
    loads.force.assign(ng, Vector<Dim>::Zero());
    loads.dragCoefficient.assign(ng, 0.0);
    loads.fluidVelocity.assign(ng, Vector<Dim>::Zero());
    thickness_.assign(ng, 1.0);
    wetted_.assign(ng, 0.0);
    porosity_.assign(ng, 1.0);
    if (ng == 0 || nf == 0) return;

    findWaterNeighbours(water, grains, waterPairs);
    const WendlandC2<Dim> kernel(couplingLength_ / WendlandC2<Dim>::supportRatio);
    const auto& xw = water.position();
    const auto& u = water.template field<Vector<Dim>>("U");
    const auto& p = water.template field<scalar>("p");
    const auto* eps = water.hasField("porosity") ? &water.template field<scalar>("porosity") : nullptr;
    const auto& d = grains.template field<scalar>("d");
    const auto& v = grains.template field<Vector<Dim>>("U");
    prepareWater(water, eps);
    const bool separable = drag_.separable();
#pragma omp parallel for schedule(static)
    for (long li = 0; li < long(ng); ++li)
    {
        const std::size_t i = std::size_t(li);
        const Vector<Dim>& xi = grains.position()[i];
        const WaterAverage at = averageWater(kernel, i, xi, xw, u, eps);
        if (at.S <= 0) continue;  // out of the water: no fluid force
        if (Dim == 2) thickness_[i] = d[i];
        const Vector<Dim> gradP = pressureGradient(i, xi, xw, p);
        // The water's share of the kernel's part that is not wall (a grain on the floor: all of it).
        const double walled = wallFill(kernel, xi);
        const double theta = std::min(1.0, at.S / std::max(1 - walled, at.S)), Vs = sphereVolume(d[i]), slip = (at.velocity - v[i]).norm();
        wetted_[i] = theta;
        porosity_[i] = at.porosity;
        if (forces_.pressureGradient) loads.force[i] -= theta * Vs * gradP;
        if (forces_.buoyancy) loads.force[i] -= theta * rho_ * Vs * forces_.gravity;
        loads.force[i] -= theta * Vs * forces_.meanPressureGradient;  // a periodic flow's drive, not in p
        loads.fluidVelocity[i] = at.velocity;
        loads.dragCoefficient[i] = theta * (separable ? DragModel::separableCoefficient(at.closure, rho_, d[i], slip)
                                                      : drag_.coefficient({at.porosity, d[i], slip}));
    }
}

template<int Dim>
double GrainFluidExchange<Dim>::spreadReaction(const ParticleSet<Dim>& water, const GrainLoads<Dim>& loads,
                                               std::vector<Vector<Dim>>& acceleration)
{
    const auto& m = water.template field<scalar>("mass");
    acceleration.resize(water.size(), Vector<Dim>::Zero());
    dragRate_.assign(water.size(), 0.0);
    // Serial over the grains, each scattering into its water neighbours (no atomics; the
    // weights of a grain sum to one, so the water receives exactly the opposite of the drag).
    for (std::size_t i = 0; i < loads.meanDrag.size() && i < thickness_.size(); ++i)
    {
        if (wetted_[i] <= 0) continue;
        // In 2D the water is per unit depth and a grain a sphere in a slab d thick.
        const Vector<Dim> reaction = -loads.meanDrag[i] / thickness_[i];
        const double beta = loads.dragCoefficient.empty() ? 0.0 : loads.dragCoefficient[i] / thickness_[i];
        for (std::size_t q = pairs_.begin(i); q < pairs_.end(i); ++q)
        {
            const std::size_t a = pairs_.neighbours[q];
            acceleration[a] += weights_[q] * reaction / m[a];
            dragRate_[a] += weights_[q] * beta / m[a];
        }
    }
    return dragRate_.empty() ? 0.0 : *std::max_element(dragRate_.begin(), dragRate_.end());
}

template class GrainFluidExchange<2>;
template class GrainFluidExchange<3>;

}  // namespace sphdem
