// The ISPH step's shift and finishStep (IsphSolver.H): particle shifting (Skillen et al. 2013) and the end
// of the step: the new positions, the speeds that choose the next step, and the guard that stops
// a step whose state is no longer finite.

#include "IsphSolver.H"

#include <limits>

namespace sphdem
{

template<int Dim>
void IsphSolver<Dim>::shift(double dt)
{
    // dr_i = -A h |u_i| dt grad C_i, grad C_i = sum_j V (1 + 0.2 (W/W(dx))^4) gradW over water and
    // walls (walls keep the water from being shifted into them). Where the support is cut by the
    // free surface only the tangential part is kept, so the surface does not diffuse outwards; a
    // shift is at most maxShift spacings per step. An inlet's buffer moves as a lattice: no shift.
    const std::size_t nf = fluid_.size();
    shift_.assign(nf, Vector<Dim>::Zero());
    if (!(settings_.shiftingCoefficient > 0)) return;
    const auto& u = *f_.u;
    const auto& surface = *f_.surface;
    const double A = settings_.shiftingCoefficient, limit = isph::maxShift * dx_;
#pragma omp parallel for schedule(static)
    for (long li = 0; li < long(nf); ++li)
    {
        const std::size_t i = std::size_t(li);
        if (isImposed(i)) continue;
        Vector<Dim> gradC = Vector<Dim>::Zero();
        bool nearSurface = surface[i] > 0;
        for (std::size_t q = supportPairs_.begin(i); q < supportPairs_.end(i); ++q)
        {
            const unsigned j = supportPairs_.neighbours[q];
            const Vector<Dim> r = predictedDisplacement(i, j);
            const double ratio = supportPairs_.W[q] / shiftW0_;
            gradC += volumeOf(j) * (1 + 0.2 * ratio * ratio * ratio * ratio) * supportPairs_.gradFactor[q] * r;
            if (j < nf && surface[j] > 0) nearSurface = true;
        }
        Vector<Dim> dr = -A * h_ * u[i].norm() * dt * gradC;
        if (nearSurface && gradC.norm() > 0)
        {
            const Vector<Dim> n = -gradC.normalized();  // out of the water
            dr -= dr.dot(n) * n;
        }
        if (dr.norm() > limit) dr *= limit / dr.norm();
        shift_[i] = dr;
    }
}

template<int Dim>
void IsphSolver<Dim>::finishStep(double dt)
{
    auto& x = *f_.x;
    const auto& u = *f_.u;
    for (std::size_t i = 0; i < fluid_.size(); ++i)
    {
        x[i] = xOld_[i] + dt * u[i] + shift_[i];
        if (settings_.periodicDomain) settings_.periodicDomain->wrap(x[i]);
    }
    updateWaveSpeed(*f_.x);
    refuseNonFiniteState(dt);
}

template<int Dim>
void IsphSolver<Dim>::updateWaveSpeed(const std::vector<Vector<Dim>>& positions)
{
    // The depth of the water along gravity, for the speed sqrt(g depth) of its surface waves.
    const Vector<Dim>& g = settings_.gravity;
    const double gn = g.stableNorm();  // finite for |g| up to 1e308
    if (!(gn > 0)) return;
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for (const Vector<Dim>& x : positions)
    {
        const double z = -x.dot(g) / gn;
        lo = std::min(lo, z);
        hi = std::max(hi, z);
    }
    waveSpeed_ = std::sqrt(gn * (hi - lo + dx_));
}

template<int Dim>
void IsphSolver<Dim>::refuseNonFiniteState(double dt)
{
    // A non-finite state stops the run here, naming the particles (at their positions before
    // the step, which the set gets back), instead of spreading NaN.
    if (nonFinite_ == 0 && std::isfinite(maxSpeed_) && std::isfinite(maxAcceleration_)) return;
    const auto& u = *f_.u;
    const auto& p = *f_.p;
    std::vector<std::size_t> bad;
    for (std::size_t i = 0; i < fluid_.size(); ++i)
        if (!std::isfinite(u[i].squaredNorm()) || !std::isfinite(p[i])) bad.push_back(i);  // (overflow too)
    *f_.x = xOld_;
    stopNonFinite(bad, "velocity or pressure after", dt, xOld_);
}

#define SPHDEM_ISPH_MEMBERS(Dim) \
    template void IsphSolver<Dim>::shift(double); \
    template void IsphSolver<Dim>::finishStep(double);
SPHDEM_FOR_BOTH_DIMENSIONS(SPHDEM_ISPH_MEMBERS)

}  // namespace sphdem
