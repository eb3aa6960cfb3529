#pragma once
// Sums of kernel quantities over an undisturbed lattice of spacing dx around a point: the bulk
// references (number density, operator normalisations) that particle methods compare against.

#include "primitives/Vector.H"

#include <array>
#include <cmath>

namespace sphdem
{

// Calls f(r) for every lattice offset r = (i, j, k) dx with |i|, |j|, |k| <= ceil(radius/dx) + 1.
template<int Dim, class F>
void forEachLatticeOffset(double dx, double radius, F&& f)
{
    const int m = int(std::ceil(radius / dx)) + 1;
    std::array<int, Dim> c;
    c.fill(-m);
    while (true)
    {
        Vector<Dim> r;
        for (int k = 0; k < Dim; ++k) r[k] = c[k] * dx;
        f(r);
        int k = 0;
        while (k < Dim && ++c[k] > m) c[k++] = -m;
        if (k == Dim) break;
    }
}

}  // namespace sphdem
