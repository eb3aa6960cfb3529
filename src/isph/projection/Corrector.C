// The ISPH step's corrector (IsphSolver.H): correct takes the pressures from the solution, then
//     u = u* - dt kappa grad p / rho0      (kappa = 1 / (c_r D) in porous zones, 1 elsewhere)
// with the conservative gradient (the negative adjoint of the divergence: energy-stable) or the
// corrected one (exact for linear p); and the water's force on the walls from the same terms.

#include "IsphSolver.H"

#include <Eigen/LU>

#include <limits>
#include <type_traits>
#include <utility>

namespace sphdem
{

template<int Dim>
void IsphSolver<Dim>::correct(double dt)
{
    pressuresFromSolution();
    applyPressureGradient(dt);
}

template<int Dim>
void IsphSolver<Dim>::pressuresFromSolution()
{
    // Water in these flows does not sustain tension: a negative pressure (a thin tongue of
    // water leaving a wall, a front tip beside the floor) is cut to zero, or it pulls those
    // few particles apart (measured: -7500 Pa at a dam-break tip, then blow-up).
    const std::size_t nf = fluid_.size();
    const auto& surface = *f_.surface;
    auto& p = *f_.p;
    for (std::size_t i = 0; i < nf; ++i)
        p[i] = row_[i] >= 0 ? pressure_[row_[i]] : isImposed(i) && surface[i] == 0 ? imposed_->pressure[i] : 0.0;
    liftPinnedClusters();
    for (std::size_t i = 0; i < nf; ++i) p[i] = std::max(p[i], 0.0);
    measurePressureNoise();
}

template<int Dim>
void IsphSolver<Dim>::measurePressureNoise()
{
    // p_i minus the kernel (Shepard) average of p over i and its water neighbours: zero for a
    // linear field on a full lattice support, the gradient times the average's offset (about
    // 0.6 dx) where a surface or a wall cuts the support, and a jumping particle's jump. Written
    // as the field pressureNoise, to find where noise comes from.
    const auto& p = *f_.p;
    auto& noise = *f_.pressureNoise;
    const std::size_t nf = fluid_.size();
    const double W0 = supportPairs_.nParticles() ? withKernel<Dim>(settings_.kernel.kernel, h_, [](const auto& k) { return k.W(0); }) : 0;
#pragma omp parallel for schedule(static)
    for (long li = 0; li < long(nf); ++li)
    {
        const std::size_t i = std::size_t(li);
        double sum = volume_[i] * W0 * p[i], weight = volume_[i] * W0;
        for (std::size_t q = supportPairs_.begin(i); q < supportPairs_.end(i); ++q)
        {
            const unsigned j = supportPairs_.neighbours[q];
            if (j >= nf) continue;
            sum += volume_[j] * supportPairs_.W[q] * p[j];
            weight += volume_[j] * supportPairs_.W[q];
        }
        noise[i] = p[i] - sum / weight;
    }
}

template<int Dim>
void IsphSolver<Dim>::liftPinnedClusters()
{
    // A pinned cluster (no free surface) has a free pressure level: lift it so that its lowest
    // pressure is zero, so that the cut of negative pressures does not change its gradients.
    if (pinned_.empty()) return;
    auto& p = *f_.p;
    const auto pinnedCluster = [&](std::size_t i) { return cluster_[i] >= 0 && pinned_[std::size_t(cluster_[i])]; };
    std::vector<double> lowest(pinned_.size(), 0.0);
    for (std::size_t i = 0; i < fluid_.size(); ++i)
        if (pinnedCluster(i)) lowest[std::size_t(cluster_[i])] = std::min(lowest[std::size_t(cluster_[i])], p[i]);
    for (std::size_t i = 0; i < fluid_.size(); ++i)
        if (pinnedCluster(i)) p[i] -= lowest[std::size_t(cluster_[i])];
}

template<int Dim>
void IsphSolver<Dim>::applyPressureGradient(double dt)
{
    findNearestWalls();
    const std::size_t nf = fluid_.size();
    auto& u = *f_.u;
    auto& rho = *f_.rho;
    const double rho0 = settings_.rho0;
    const bool conservative = settings_.pressureGradient == PressureGradient::conservative;
    double maxSpeed = 0, maxAcceleration = 0;
    long nonFinite = 0;
#pragma omp parallel for schedule(static) reduction(max : maxSpeed, maxAcceleration) reduction(+ : nonFinite)
    for (long li = 0; li < long(nf); ++li)
    {
        const std::size_t i = std::size_t(li);
        rho[i] = rho0 * (porous() ? porosity(i) : 1.0) * densityRatio_[i];  // the apparent density
        if (isImposed(i))
        {
            u[i] = imposed_->velocity[i];
            maxSpeed = std::max(maxSpeed, u[i].norm());
            continue;
        }
        const Vector<Dim> gradP = conservative ? conservativeGradient(i, dt, nullptr) : correctedGradient(i);
        Vector<Dim> uNew = uStar_[i] - (porous() ? dt * kappa_[i] : dt) / rho0 * gradP;
        if (nearestWall_[i] >= 0) walls_.stopPenetration(uNew, std::size_t(nearestWall_[i]), wallGap_[i]);
        maxAcceleration = std::max(maxAcceleration, ((uNew - u[i]) / dt).norm());
        u[i] = uNew;
        maxSpeed = std::max(maxSpeed, uNew.norm());
        if (!std::isfinite(uNew.squaredNorm())) ++nonFinite;
    }
    maxSpeed_ = maxSpeed;
    maxAcceleration_ = maxAcceleration;
    nonFinite_ = nonFinite;
}

template<int Dim>
Vector<Dim> IsphSolver<Dim>::correctedGradient(std::size_t i) const
{
    // B sum V (p_j - p_i) gradW over the water neighbours, with B = [sum V (x_j - x_i) (x) gradW]^-1
    // over the same neighbours: exact for linear pressure fields also where the support is cut by
    // the free surface or a wall.
    const std::size_t nf = fluid_.size();
    const auto& p = *f_.p;
    Vector<Dim> sum = Vector<Dim>::Zero();
    Tensor<Dim> moment = Tensor<Dim>::Zero();
    for (std::size_t q = supportPairs_.begin(i); q < supportPairs_.end(i); ++q)
    {
        const unsigned j = supportPairs_.neighbours[q];
        if (j >= nf) continue;
        const Vector<Dim> r = predictedDisplacement(i, j);
        const Vector<Dim> gradW = supportPairs_.gradFactor[q] * r;
        sum += volume_[j] * (p[j] - p[i]) * gradW;
        moment -= volume_[j] * r * gradW.transpose();
    }
    Tensor<Dim> B;
    bool invertible = false;
    double determinant = 0;
    moment.computeInverseAndDetWithCheck(B, determinant, invertible);
    return invertible && std::abs(determinant) > isph::minMomentDeterminant ? Vector<Dim>(B * sum) : sum;
}

template<int Dim>
template<class WallTerm>
Vector<Dim> IsphSolver<Dim>::conservativeGradient(std::size_t i, double dt, WallTerm&& onWall) const
{
    // grad p_i = c sum_j V (p_i + p_j) gradW_ij over water and walls: the negative adjoint of the
    // divergence c sum_j V (u_j - u_i).gradW_ij of the pressure equation (c = gradientScale_, which
    // makes both exact on the lattice), so the projection can only
    // take kinetic energy out of the flow, and every pair pushes apart (p >= 0). A wall particle
    // carries the ghost pressure of the projection's wall condition, p_w = p_i + (x_w - x_i).grad_t p
    // - rho0/dt (u*.n)(n.(x_i - x_w)), with the tangential gradient grad_t p from the corrected one:
    // then still water beside a wall of any orientation stays hydrostatic. Measured (doc/isph.md):
    // with the corrected gradient alone a dam break gains energy at the far wall's impact
    // (+13 J on 3.7 J at a/20 by 0.72 s) and blows up; with this one it loses energy steadily.
    // The walls' spring beyond its bound per step is taken out (wallSpringExcess).
    const std::size_t nf = fluid_.size();
    Vector<Dim> gradP = Vector<Dim>::Zero(), corrected, zWater = Vector<Dim>::Zero(), zWall = Vector<Dim>::Zero();
    bool haveCorrected = false;  // needed only beside walls
    const auto wallTerm = [&](std::size_t q, unsigned j, const Vector<Dim>& r) {
        if (!haveCorrected) corrected = correctedGradient(i), haveCorrected = true;
        const double k = porous() ? kappa_[i] : 1.0;  // porous: kappa dp/dn stops u*.n
        const double pw = walls_.ghostPressure((*f_.p)[i], r, corrected, settings_.rho0 / (k * dt), uStar_[i], j - nf);
        return Vector<Dim>(gradientScale_ * volume0_ * ((*f_.p)[i] + pw) * supportPairs_.gradFactor[q] * r);
    };
    for (std::size_t q = supportPairs_.begin(i); q < supportPairs_.end(i); ++q)
    {
        const unsigned j = supportPairs_.neighbours[q];
        const Vector<Dim> r = predictedDisplacement(i, j);
        if (j < nf) gradP += gradientScale_ * volume_[j] * ((*f_.p)[i] + (*f_.p)[j]) * supportPairs_.gradFactor[q] * r;
        else
        {
            gradP += wallTerm(q, j, r);
            zWall += volume0_ * supportPairs_.gradFactor[q] * r;
        }
    }
    if (zWall.squaredNorm() == 0) return gradP;
    // The water's z only beside walls (a second pass over a few particles' pairs costs less than
    // summing it for all: 7% of the corrector).
    for (std::size_t q = supportPairs_.begin(i); q < supportPairs_.end(i); ++q)
        if (const unsigned j = supportPairs_.neighbours[q]; j < nf) zWater += volume_[j] * supportPairs_.gradFactor[q] * predictedDisplacement(i, j);
    // The walls' share of the spring, per unit of V0 gradW, and the fraction of it taken out.
    const auto [share, removed] = wallSpringExcess(i, dt, zWater, zWall);
    gradP -= removed * share * zWall;
    if constexpr (!std::is_same_v<std::decay_t<WallTerm>, std::nullptr_t>)
        for (std::size_t q = supportPairs_.begin(i); q < supportPairs_.end(i); ++q)
        {
            const unsigned j = supportPairs_.neighbours[q];
            if (j < nf) continue;
            const Vector<Dim> r = predictedDisplacement(i, j);
            onWall(j - nf, Vector<Dim>(wallTerm(q, j, r) - removed * share * volume0_ * supportPairs_.gradFactor[q] * r));
        }
    return gradP;
}

template<int Dim>
std::pair<double, double> IsphSolver<Dim>::wallSpringExcess(std::size_t i, double dt, const Vector<Dim>& zWater,
                                                             const Vector<Dim>& zWall) const
{
    // For a constant pressure the sum is 2 c p_i (z_water + z_wall), z = sum V gradW over the water
    // or the wall neighbours: zero on a full lattice, but the wall particles complete the support
    // the water misses only for water a lattice spacing off them. Otherwise they act as a spring
    // of stiffness ~ p_i: the walls' share (1 - s) 2 c p_i z_wall beyond s, the scale at which they
    // would complete it along z_wall (s = -z_water.z_wall / |z_wall|^2, in [0, 2]). Under an
    // impact's pressure that spring threw water a spacing off the wall into it in one step, and
    // the next steps grew ninefold each however short (doc/isph.md, "Time step"): it may move a
    // particle at most maxWallSpringShift spacings a step, and the excess is taken out. Returns
    // (1 - s) 2 c p_i and the fraction of it taken out (0 in still water and where the step is short).
    const double s = std::clamp(-zWater.dot(zWall) / zWall.squaredNorm(), 0.0, 2.0);
    const double share = (1 - s) * 2 * gradientScale_ * (*f_.p)[i];
    const double k = porous() ? kappa_[i] : 1.0;
    const double shift = dt * dt * k / settings_.rho0 * std::abs(share) * zWall.norm();
    const double bound = isph::maxWallSpringShift * dx_;
    return {share, shift > bound ? 1 - bound / shift : 0.0};
}

template<int Dim>
void IsphSolver<Dim>::findNearestWalls()
{
    // Distance of each water particle at its predicted position to the nearest wall surface
    // (through the closest wall particle within the kernel support: its normal and distance to
    // the true surface), from all_.
    const std::size_t nf = fluid_.size();
    nearestWall_.assign(nf, -1);
    wallGap_.assign(nf, std::numeric_limits<double>::max());
    if (!walls_.set()) return;
#pragma omp parallel for schedule(static)
    for (long li = 0; li < long(nf); ++li)
    {
        const std::size_t i = std::size_t(li);
        double closest = std::numeric_limits<double>::max();
        for (std::size_t q = supportPairs_.begin(i); q < supportPairs_.end(i); ++q)
        {
            const unsigned j = supportPairs_.neighbours[q];
            if (j < nf) continue;
            const Vector<Dim> r = predictedDisplacement(i, j);
            if (r.squaredNorm() < closest)
            {
                closest = r.squaredNorm();
                nearestWall_[i] = long(j - nf);
                wallGap_[i] = walls_.gap(r, j - nf);
            }
        }
    }
}

template<int Dim>
void IsphSolver<Dim>::wallForces(std::vector<Vector<Dim>>& pressure, std::vector<Vector<Dim>>& viscous) const
{
    const std::size_t nw = walls_.size();
    pressure.assign(nw, Vector<Dim>::Zero());
    viscous.assign(nw, Vector<Dim>::Zero());
    // No walls, no step taken yet, or water added, removed or reordered since the step (its pairs
    // would name other particles): no forces.
    if (nw == 0 || lastDt_ <= 0 || sortedSinceStep_ || supportPairs_.nParticles() != fluid_.size()) return;
    // Serial over the water (each scatters into its walls): this runs at a function object's
    // write times only. The pair geometry is the last step's, at the predicted positions.
    const std::size_t nf = fluid_.size();
    const auto& m = *f_.mass;
    const auto& u = *f_.u;
    const double rho0 = settings_.rho0, nu = settings_.nu;
    for (std::size_t i = 0; i < nf; ++i)
    {
        if (isImposed(i)) continue;
        // The water's acceleration from a wall term is -(kappa / rho0) term: the wall gets the opposite force.
        const double k = porous() ? kappa_[i] : 1.0;
        conservativeGradient(i, lastDt_, [&](std::size_t w, const Vector<Dim>& term) { pressure[w] += m[i] * k / rho0 * term; });
        // (nu_E / c_r divided out, as the predictor's 1/c_r times nu_E may differ in the last bit)
        const PorousCoefficients<Dim>* c = in_.porous;
        const double nuFactor = (c && !c->viscosityFactor.empty() ? c->viscosityFactor[i] : 1.0) / (c && !c->inertia.empty() ? c->inertia[i] : 1.0);
        for (std::size_t q = supportPairs_.begin(i); q < supportPairs_.end(i); ++q)
        {
            const unsigned j = supportPairs_.neighbours[q];
            if (j < nf) continue;
            const Vector<Dim> r = predictedDisplacement(i, j);
            const double r2 = r.squaredNorm();
            const double F = laplacianScale_ * supportPairs_.gradFactor[q] * r2 / (r2 + eta2_);
            viscous[j - nf] -= m[i] * nuFactor * 2 * nu * volume0_ * F * walls_.velocityJump(u[i], r, j - nf);
        }
    }
}

#define SPHDEM_ISPH_MEMBERS(Dim) \
    template void IsphSolver<Dim>::correct(double); \
    template void IsphSolver<Dim>::applyPressureGradient(double); \
    template void IsphSolver<Dim>::wallForces(std::vector<Vector<Dim>>&, std::vector<Vector<Dim>>&) const;
SPHDEM_FOR_BOTH_DIMENSIONS(SPHDEM_ISPH_MEMBERS)

}  // namespace sphdem
