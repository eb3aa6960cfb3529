// The ISPH step's detectFreeSurface (IsphSolver.H): the apparent density at the predicted
// positions, the free-surface particles, the weight with which the free surface's Dirichlet
// condition enters each pressure row, and the water clusters whose pressure level no boundary fixes.
//
// The free surface as the support it misses (with the default, conservative gradient): every
// water particle keeps its pressure row; where the free surface cuts a particle's kernel support,
// the row gains the Dirichlet condition p = 0 on the missing part (missingSupportWeight), a weight
// that vanishes continuously where the support fills. Measured against p = 0
// imposed on the particles flagged as free surface (a dam break against a far wall, 10 mm; the
// still tank): a flag is binary, and water at a cavity or in a gap at a wall crosses the threshold
// back and forth, so its pressure jumped between 0 and its neighbours' every step and took a
// region of the water with it (wall-probe jumps of 2.7 rho g H between two samples, 0.32 now;
// still-tank pressure errors of up to 38% of rho g H at single times, at most 1.49% now). And the surface
// particle's own pressure is now that of its depth, not zero half a spacing below the surface.
// With the corrected gradient the particles flagged as free surface keep p = 0 (measured: the
// corrected gradient with this condition lets the still tank's top corner gain energy and stop).

#include "IsphSolver.H"

#include <algorithm>
#include <cmath>

namespace sphdem
{

template<int Dim>
void IsphSolver<Dim>::detectFreeSurface()
{
    withKernel<Dim>(settings_.kernel.kernel, h_, [&](const auto& kernel) { densityAtPrediction(kernel); });
    auto& surface = *f_.surface;
    missingSupport_.resize(fluid_.size());
#pragma omp parallel for schedule(static)
    for (long li = 0; li < long(fluid_.size()); ++li)
    {
        const std::size_t i = std::size_t(li);
        densityRatio_[i] /= n0_;
        surface[i] = densityRatio_[i] < settings_.freeSurfaceThreshold ? 1.0 : 0.0;
        missingSupport_[i] = hardSurface_ ? 0.0 : missingSupportWeight(presentSupport_[i]);
    }
    pinFloatingClusters(surface);
}

template<int Dim>
template<class Kernel>
void IsphSolver<Dim>::densityAtPrediction(const Kernel& kernel)
{
    // The apparent density over its target eps_i rho0 (unnormalised), summed while the support
    // pairs at x* are cached for the sweeps that follow. Porous zones: water neighbours weighted
    // by the water volume they carry relative to a lattice cell of i's medium, walls as if filled
    // with that medium (weights exactly 1 in clear water).
    const std::size_t nf = fluid_.size();
    const double V = volume0_;
    const bool porousWater = porous();
    const double* eps = porousWater ? in_.porous->porosity->data() : nullptr;
    densityRatio_.resize(nf);
    presentSupport_.resize(nf);
#pragma omp parallel for schedule(static)
    for (long li = 0; li < long(nf); ++li)
    {
        densityRatio_[std::size_t(li)] = (porousWater ? volume_[std::size_t(li)] / V : 1.0) * kernel.W(0);
        presentSupport_[std::size_t(li)] = 0;
    }
    // The same pass sums the Laplacian weight of the neighbours each row has, for the free
    // surface's missing support (a sweep of its own cost 4% of a 2D dam break's step).
    const bool weighSupport = !hardSurface_;
    buildSupportPairs(pairs_, all_, cells_.domain(), kernel, support_, supportPairs_, [&](std::size_t i, unsigned j, const PairGeometry& g) {
        const double weight = porousWater && j < nf ? eps[j] * volume_[j] / (eps[i] * V) : 1.0;
        densityRatio_[i] += weight * g.W;
        if (weighSupport) presentSupport_[i] -= laplacianScale_ * 2 * volumeOf(j) * g.gradFactor * g.r2 / (g.r2 + eta2_);
    });
}

template<int Dim>
double IsphSolver<Dim>::missingSupportWeight(double present) const
{
    // The Laplacian weight sum 2 V |F| of a particle's water and wall neighbours (present)
    // against a full lattice's (latticeDiagonal_) is the weight of the neighbours it misses. They
    // stand for mirror images beyond the free surface, p = -p_i, so that p = 0 lies halfway
    // between the particle and them: twice that weight on the diagonal. A row missing less than
    // 1 - freeSurfaceThreshold of the full weight (disorder, not a surface) gets none, and the
    // weight fades in linearly over the next as much, so that it is continuous. Measured on
    // still water on a floor (testIsphStages): the top layer reads rho g dx (0.56) for the exact
    // 0.5 (missing neighbours at p = 0 instead of mirrored: 1.33; the mirror read without the
    // fade, from 1 - threshold, 0.66).
    const double allowed = (1 - settings_.freeSurfaceThreshold) * latticeDiagonal_;
    const double missing = std::max(0.0, latticeDiagonal_ - present);
    return 2 * missing * std::clamp((missing - allowed) / allowed, 0.0, 1.0);
}

template<int Dim>
double IsphSolver<Dim>::densityError(std::size_t i) const
{
    // 1 - rho*/(eps rho0), the density-invariance source. Where the free surface cuts the support
    // the number density measures the cut, not a compression: the error is faded out linearly
    // between a full support and freeSurfaceThreshold, so that the source is continuous where a
    // particle crosses the threshold (measured: with a cut-off there instead, the far-wall probes
    // of the dam break oscillated between successive steps by 0.2 rho g H, 0.004 now).
    const double ratio = densityRatio_[i];
    if (hardSurface_) return 1 - ratio;
    const double threshold = settings_.freeSurfaceThreshold;
    return (1 - ratio) * std::clamp((ratio - threshold) / (1 - threshold), 0.0, 1.0);
}

template<int Dim>
void IsphSolver<Dim>::pinFloatingClusters(std::vector<scalar>& surface)
{
    // Water connected (within the kernel support) to no given pressure has its pressure defined
    // only up to a constant: a closed or periodic box, or a lump of water resting against a wall
    // whose particles all have full supports. The pressure matrix would be singular there, so the
    // lowest-density particle of each such cluster gets p = 0. A given pressure: a free surface
    // (a row with a missing support; with the hard surface, a particle flagged as free surface),
    // or imposed water.
    // The clusters are the components of the pairs of water with rows, united on all threads;
    // each is numbered by its smallest member, in ascending order, whatever the thread count.
    const std::size_t nf = fluid_.size();
    const auto hasRow = [&](std::size_t i) { return !isImposed(i) && (!hardSurface_ || surface[i] == 0); };
    clusters_.reset(nf);
    touchesSurface_.assign(nf, 0);
#pragma omp parallel for schedule(static)
    for (long li = 0; li < long(nf); ++li)
    {
        const std::size_t i = std::size_t(li);
        if (!hasRow(i)) continue;
        if (missingSupport_[i] > 0) touchesSurface_[i] = 1;
        for (std::size_t q = supportPairs_.begin(i); q < supportPairs_.end(i); ++q)
        {
            const unsigned j = supportPairs_.neighbours[q];
            if (j >= nf || supportPairs_.gradFactor[q] == 0) continue;
            if (!hasRow(j)) touchesSurface_[i] = 1;  // both hold a given pressure
            else if (j > i) clusters_.unite(unsigned(i), j);
        }
    }
    cluster_.assign(nf, -1);
    pinned_.clear();
    lowestInCluster_.clear();
    for (std::size_t i = 0; i < nf; ++i)
    {
        if (!hasRow(i)) continue;
        const unsigned root = clusters_.find(unsigned(i));
        if (root == i)
        {
            cluster_[i] = int(pinned_.size());
            pinned_.push_back(1);
            lowestInCluster_.push_back(i);
        }
        const std::size_t c = std::size_t(cluster_[root]);  // root <= i: numbered already
        cluster_[i] = int(c);
        if (touchesSurface_[i]) pinned_[c] = 0;
        if (densityRatio_[i] < densityRatio_[lowestInCluster_[c]]) lowestInCluster_[c] = i;
    }
    givenZero_.assign(nf, 0);
    for (std::size_t i = 0; i < nf; ++i) givenZero_[i] = hardSurface_ && surface[i] > 0;
    for (std::size_t c = 0; c < pinned_.size(); ++c)
        if (pinned_[c]) surface[lowestInCluster_[c]] = 1, givenZero_[lowestInCluster_[c]] = 1;
}

#define SPHDEM_ISPH_MEMBERS(Dim) \
    template void IsphSolver<Dim>::detectFreeSurface(); \
    template double IsphSolver<Dim>::densityError(std::size_t) const;
SPHDEM_FOR_BOTH_DIMENSIONS(SPHDEM_ISPH_MEMBERS)

}  // namespace sphdem
