#pragma once
// The box the particles live in and which directions are periodic. Periodic directions wrap
// positions and take the minimum image of every pair displacement.

#include "primitives/Vector.H"

#include <array>
#include <cmath>

namespace sphdem
{

template<int Dim>
struct Domain
{
    Vector<Dim> lower = Vector<Dim>::Zero();
    Vector<Dim> upper = Vector<Dim>::Ones();
    std::array<bool, Dim> periodic{};

    Vector<Dim> length() const { return upper - lower; }

    // x_i - x_j, shortest over the periodic images (plain x_i - x_j where nothing is periodic).
    Vector<Dim> displacement(const Vector<Dim>& xi, const Vector<Dim>& xj) const
    {
        Vector<Dim> d = xi - xj;
        for (int k = 0; k < Dim; ++k)
        {
            if (!periodic[k]) continue;
            const double L = upper[k] - lower[k];
            d[k] -= L * std::round(d[k] / L);
        }
        return d;
    }

    // Brings a position back into [lower, upper) along periodic directions.
    void wrap(Vector<Dim>& x) const
    {
        for (int k = 0; k < Dim; ++k)
        {
            if (!periodic[k]) continue;
            const double L = upper[k] - lower[k];
            x[k] -= L * std::floor((x[k] - lower[k]) / L);
        }
    }
};

}  // namespace sphdem
