#include "CellList.H"
#include "error/FatalError.H"
#include "primitives/NumberText.H"

#include <algorithm>
#include <string>

namespace sphdem
{

template<int Dim>
void CellList<Dim>::build(const std::vector<Vector<Dim>>& x, double radius, const Domain<Dim>& domain)
{
    if (!(radius > 0)) throw FatalError("neighbour search radius must be > 0, found " + numberText(radius));
    domain_ = domain;
    radius_ = radius;
    long total = 1;
    for (int k = 0; k < Dim; ++k)
    {
        const double L = domain.upper[k] - domain.lower[k];
        if (!(L > 0)) throw FatalError("neighbour search: the domain has no extent in direction " + std::to_string(k));
        if (domain.periodic[k] && radius > 0.5 * L)
            throw FatalError("neighbour search: the periodic length " + numberText(L) + " in direction "
                             + std::to_string(k) + " must be at least twice the search radius "
                             + numberText(radius));
        // Cap the grid at ~1e8 cells overall: a few huge-domain cases must not exhaust memory.
        n_[k] = std::max(1L, std::min(long(std::floor(L / radius)), long(std::pow(1e8, 1.0 / Dim))));
        cellSize_[k] = L / double(n_[k]);
        total *= n_[k];
    }
    cellStart_.assign(std::size_t(total) + 1, 0);
    cellOfParticle_.resize(x.size());
    const long n = long(x.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) cellOfParticle_[std::size_t(i)] = unsigned(cellOf(x[std::size_t(i)]));
    for (std::size_t i = 0; i < x.size(); ++i) ++cellStart_[cellOfParticle_[i] + 1];
    for (long c = 0; c < total; ++c) cellStart_[std::size_t(c) + 1] += cellStart_[std::size_t(c)];
    particles_.resize(x.size());
    std::vector<unsigned> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < x.size(); ++i) particles_[fill[cellOfParticle_[i]]++] = unsigned(i);
}

template<int Dim>
std::array<long, Dim> CellList<Dim>::cellCoordinates(const Vector<Dim>& x) const
{
    std::array<long, Dim> c;
    for (int k = 0; k < Dim; ++k)
    {
        double s = (x[k] - domain_.lower[k]) / cellSize_[k];
        if (domain_.periodic[k]) s -= double(n_[k]) * std::floor(s / double(n_[k]));
        c[k] = std::clamp(long(std::floor(s)), 0L, n_[k] - 1);
    }
    return c;
}

template<int Dim>
long CellList<Dim>::cellIndex(const std::array<long, Dim>& c) const
{
    long index = 0;
    for (int k = Dim - 1; k >= 0; --k) index = index * n_[k] + c[k];
    return index;
}

template<int Dim>
long CellList<Dim>::cellOf(const Vector<Dim>& x) const
{
    return cellIndex(cellCoordinates(x));
}

template class CellList<2>;
template class CellList<3>;

}  // namespace sphdem
