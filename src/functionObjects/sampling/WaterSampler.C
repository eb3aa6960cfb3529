#include "WaterSampler.H"

#include "kernels/Kernels.H"
#include "particleSet/ParticleVolume.H"

#include <algorithm>

namespace sphdem
{

template<int Dim>
WaterSampler<Dim>::WaterSampler(const ParticleSet<Dim>& water, double smoothingLength, double rho,
                                const std::vector<const ParticleSet<Dim>*>& walls, double wallVolume)
    : water_(water), h_(smoothingLength)
{
    const auto& m = water.template field<scalar>("mass");
    const bool porous = water.hasField("porosity");
    all_ = water.position();
    volume_.resize(water.size());
    for (std::size_t a = 0; a < water.size(); ++a)
        volume_[a] = particleVolume(m[a], porous ? water.template field<scalar>("porosity")[a] : 1.0, rho);
    for (const ParticleSet<Dim>* w : walls)
    {
        all_.insert(all_.end(), w->position().begin(), w->position().end());
        volume_.resize(all_.size(), wallVolume);
    }
    const double support = WendlandC2<Dim>::supportRatio * h_;
    Domain<Dim> box;
    box.lower = Vector<Dim>::Constant(-support), box.upper = Vector<Dim>::Constant(support);
    if (!all_.empty())
    {
        box.lower = box.upper = all_.front();
        for (const auto& x : all_) box.lower = box.lower.cwiseMin(x), box.upper = box.upper.cwiseMax(x);
        box.lower.array() -= support, box.upper.array() += support;
    }
    cells_.build(all_, support, box);
}

template<int Dim>
template<class F>
void WaterSampler<Dim>::forNear(const Vector<Dim>& x, F&& f) const
{
    const WendlandC2<Dim> kernel(h_);
    const double support = WendlandC2<Dim>::supportRatio * h_;
    // Outside the cells' box nothing is near (the list would clamp the query into its edge cells).
    const Domain<Dim>& box = cells_.domain();
    if (((x - box.lower).array() < 0).any() || ((x - box.upper).array() > 0).any()) return;
    cells_.forNeighbourCells(cells_.cellCoordinates(x), [&](long cell) {
        for (unsigned k = cells_.cellStart()[std::size_t(cell)]; k < cells_.cellStart()[std::size_t(cell) + 1]; ++k)
        {
            const unsigned a = cells_.particles()[k];
            const double r = (x - all_[a]).norm();
            if (r < support) f(a, volume_[a] * kernel.W(r));
        }
    });
}

template<int Dim>
double WaterSampler<Dim>::wet(const Vector<Dim>& x) const
{
    const std::size_t nf = water_.size();
    double water = 0, wall = 0;
    forNear(x, [&](unsigned a, double w) { (a < nf ? water : wall) += w; });
    return water > 0 ? std::min(1.0, water / std::max(1 - wall, water)) : 0.0;
}

template<int Dim>
WaterSample<Dim> WaterSampler<Dim>::at(const Vector<Dim>& x) const
{
    const std::size_t nf = water_.size();
    const auto& p = water_.template field<scalar>("p");
    const auto& u = water_.template field<Vector<Dim>>("U");
    const auto* eps = water_.hasField("porosity") ? &water_.template field<scalar>("porosity") : nullptr;
    WaterSample<Dim> s;
    double porosity = 0, wall = 0;
    forNear(x, [&](unsigned a, double w) {
        if (a >= nf)
        {
            wall += w;
            return;
        }
        s.fill += w;
        s.p += w * p[a];
        s.U += w * u[a];
        porosity += w * (eps ? (*eps)[a] : 1.0);
    });
    if (s.fill > 0)
    {
        s.p /= s.fill, s.U /= s.fill, s.porosity = porosity / s.fill;
        s.wet = std::min(1.0, s.fill / std::max(1 - wall, s.fill));
    }
    return s;
}

template class WaterSampler<2>;
template class WaterSampler<3>;

}  // namespace sphdem
