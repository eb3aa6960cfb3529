#include "GrainPorosity.H"

#include "particleSet/GrainVolume.H"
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
void GrainPorosity<Dim>::sums(const ParticleSet<Dim>& water, const ParticleSet<Dim>& grains, double rho, bool withRate)
{
    const std::size_t nf = water.size(), ng = grains.size();
    water_.resize(nf);
    solid_.resize(nf);
    solidRate_.assign(withRate ? nf : 0, 0.0);
    if (nf == 0) return;
    // One list of water and grains; the water queries it within h_c.
    all_.resize(nf + ng);
    std::copy(water.position().begin(), water.position().end(), all_.begin());
    std::copy(grains.position().begin(), grains.position().end(), all_.begin() + long(nf));
    cells_.build(all_, couplingLength_, enclosingDomain(all_, couplingLength_));
    buildPairList(water.position(), all_, cells_, couplingLength_, true, pairs_);

    const WendlandC2<Dim> kernel(couplingLength_ / WendlandC2<Dim>::supportRatio);
    // Per particle once: the water's own volume, the grains' solid volume.
    const auto& mass = water.template field<scalar>("mass");
    const auto& d = grains.template field<scalar>("d");
    const auto* v = withRate ? &grains.template field<Vector<Dim>>("U") : nullptr;
    volume_.resize(nf + ng);
    for (std::size_t a = 0; a < nf; ++a) volume_[a] = mass[a] / rho;
    for (std::size_t i = 0; i < ng; ++i) volume_[nf + i] = solidVolume<Dim>(d[i]);
#pragma omp parallel for schedule(static)
    for (long la = 0; la < long(nf); ++la)
    {
        const std::size_t a = std::size_t(la);
        double w = volume_[a] * kernel.W(0), s = 0, rate = 0;
        for (std::size_t q = pairs_.begin(a); q < pairs_.end(a); ++q)
        {
            const unsigned j = pairs_.neighbours[q];
            const Vector<Dim> r = water.position()[a] - all_[j];
            const double rn = r.norm();
            (j < nf ? w : s) += volume_[j] * kernel.W(rn);
            if (v && j >= nf && rn > 0) rate += volume_[j] * kernel.dWdr(rn) / rn * r.dot((*v)[j - nf]);
        }
        water_[a] = w;
        solid_[a] = s;
        if (v) solidRate_[a] = rate;
    }
}

template<int Dim>
void GrainPorosity<Dim>::compute(const ParticleSet<Dim>& water, const ParticleSet<Dim>& grains, double rho,
                                 std::vector<double>& eps, std::vector<double>* rate)
{
    const std::size_t nf = water.size();
    sums(water, grains, rho, rate != nullptr);
    eps.resize(nf);
    if (rate) rate->assign(nf, 0.0);
    for (std::size_t a = 0; a < nf; ++a)
    {
        const double mixture = water_[a] + solid_[a], share = water_[a] / mixture;
        eps[a] = std::max(minPorosity_, share);
        if (rate && share > minPorosity_) (*rate)[a] = solidRate_[a] / mixture;
    }
}

template<int Dim>
void GrainPorosity<Dim>::fromLattice(const ParticleSet<Dim>& water, const ParticleSet<Dim>& grains, double rho,
                                     std::vector<double>& eps)
{
    const std::size_t nf = water.size();
    sums(water, grains, rho, false);
    eps.resize(nf);
    const double minFilled = 0.25;  // a kernel less than a quarter filled (a splash, a corner) is not scaled further
    for (std::size_t a = 0; a < nf; ++a) eps[a] = std::max(minPorosity_, 1 - solid_[a] / std::clamp(water_[a], minFilled, 1.0));
}

template class GrainPorosity<2>;
template class GrainPorosity<3>;

}  // namespace sphdem
