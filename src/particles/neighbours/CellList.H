#pragma once
// Cell-linked list: particles binned into cubic cells no smaller than the search radius, stored
// as a counting sort (cellStart / particles), so a neighbour query visits 3^Dim cells.
// Positions outside the box are clamped into the edge cells, which keeps queries exact.

#include "Domain.H"

#include <vector>

namespace sphdem
{

template<int Dim>
class CellList
{
public:
    // Bins `x` into cells of at least `radius` over `domain`.
    void build(const std::vector<Vector<Dim>>& x, double radius, const Domain<Dim>& domain);

    const Domain<Dim>& domain() const { return domain_; }
    double radius() const { return radius_; }
    std::size_t nCells() const { return cellStart_.size() - 1; }
    const std::array<long, Dim>& cellsPerDirection() const { return n_; }

    // Cell index of a position (clamped into the grid).
    long cellOf(const Vector<Dim>& x) const;
    std::array<long, Dim> cellCoordinates(const Vector<Dim>& x) const;
    long cellIndex(const std::array<long, Dim>& c) const;

    // Particles of cell c are particles()[cellStart()[c] .. cellStart()[c+1]).
    const std::vector<unsigned>& cellStart() const { return cellStart_; }
    const std::vector<unsigned>& particles() const { return particles_; }

    // The particle order "by cell": reordering a set by it makes neighbours neighbours in memory.
    std::vector<std::size_t> cellOrder() const { return {particles_.begin(), particles_.end()}; }

    // Calls f(cell) for each distinct cell around (and including) cell coordinates c.
    template<class F> void forNeighbourCells(const std::array<long, Dim>& c, F&& f) const;

private:
    Domain<Dim> domain_;
    double radius_ = 0;
    std::array<long, Dim> n_{};
    Vector<Dim> cellSize_;
    std::vector<unsigned> cellStart_{0};
    std::vector<unsigned> particles_;
    std::vector<unsigned> cellOfParticle_;
};

template<int Dim>
template<class F>
void CellList<Dim>::forNeighbourCells(const std::array<long, Dim>& c, F&& f) const
{
    // Offsets -1..1 per direction; with wrapping, fewer than three cells may alias, so
    // periodic directions with one or two cells visit each distinct cell once.
    std::array<long, Dim> lo, hi;
    for (int k = 0; k < Dim; ++k)
    {
        if (domain_.periodic[k] && n_[k] < 3)
        {
            lo[k] = 0;
            hi[k] = n_[k] - 1;
        }
        else
        {
            lo[k] = domain_.periodic[k] ? c[k] - 1 : std::max(c[k] - 1, 0L);
            hi[k] = domain_.periodic[k] ? c[k] + 1 : std::min(c[k] + 1, n_[k] - 1);
        }
    }
    std::array<long, Dim> q = lo;
    while (true)
    {
        std::array<long, Dim> w = q;
        for (int k = 0; k < Dim; ++k)
            if (domain_.periodic[k]) w[k] = (w[k] % n_[k] + n_[k]) % n_[k];
        f(cellIndex(w));
        int k = 0;
        while (k < Dim && ++q[k] > hi[k])
        {
            q[k] = lo[k];
            ++k;
        }
        if (k == Dim) break;
    }
}

extern template class CellList<2>;
extern template class CellList<3>;

}  // namespace sphdem
