#include "GrainPorosity.H"

#include "GrainVolume.H"
#include "error/FatalError.H"
#include "solver/GrainPairs.H"
#include "kernels/Kernels.H"

#include <algorithm>
#include <cmath>

namespace sphdem
{

template<int Dim>
GrainPorosity<Dim>::GrainPorosity(double couplingLength, double minPorosity)
    : couplingLength_(couplingLength), minPorosity_(minPorosity)
{
    if (!(couplingLength > 0)) throw FatalError("the coupling length must be > 0");
    if (!(minPorosity > 0 && minPorosity < 1)) throw FatalError("the porosity floor must lie in (0, 1)");
}

template<int Dim>
void GrainPorosity<Dim>::compute(const ParticleSet<Dim>& water, const ParticleSet<Dim>& grains, double rho,
                                 std::vector<double>& eps)
{
    const std::size_t nf = water.size(), ng = grains.size();
    eps.resize(nf, 1.0);
    if (nf == 0) return;
    // One list of water and grains; the water queries it within h_c.
    all_.resize(nf + ng);
    std::copy(water.position().begin(), water.position().end(), all_.begin());
    std::copy(grains.position().begin(), grains.position().end(), all_.begin() + long(nf));
    cells_.build(all_, couplingLength_, enclosingDomain(all_, couplingLength_));
    buildPairList(water.position(), all_, cells_, couplingLength_, true, pairs_);

    const WendlandC2<Dim> kernel(couplingLength_ / WendlandC2<Dim>::supportRatio);
    // Per particle once: the water's mixture volume, the grains' solid volume.
    const auto& mass = water.template field<scalar>("mass");
    const auto& d = grains.template field<scalar>("d");
    volume_.resize(nf + ng);
    for (std::size_t a = 0; a < nf; ++a) volume_[a] = mass[a] / (eps[a] * rho);
    for (std::size_t i = 0; i < ng; ++i) volume_[nf + i] = solidVolume<Dim>(d[i]);
    // A kernel less than a quarter filled (a splash, a corner) is not scaled further.
    const double minFilled = 0.25;
    next_.resize(nf);
#pragma omp parallel for schedule(static) if (nf > 8192)
    for (long la = 0; la < long(nf); ++la)
    {
        const std::size_t a = std::size_t(la);
        double solid = 0, filled = volume_[a] * kernel.W(0);
        for (std::size_t q = pairs_.begin(a); q < pairs_.end(a); ++q)
        {
            const unsigned j = pairs_.neighbours[q];
            const double W = kernel.W((water.position()[a] - all_[j]).norm());
            (j < nf ? filled : solid) += volume_[j] * W;
        }
        const double shepard = std::clamp(filled, minFilled, 1.0);
        next_[a] = std::max(minPorosity_, 1 - solid / shepard);
    }
    eps.swap(next_);
}

template class GrainPorosity<2>;
template class GrainPorosity<3>;

}  // namespace sphdem
