#include "Lattice.H"
#include "error/FatalError.H"

#include <cmath>

namespace sphdem
{

template<int Dim>
double latticeCellVolume(double spacing, LatticeType type)
{
    if (type == LatticeType::square) return std::pow(spacing, Dim);
    return Dim == 2 ? spacing * spacing * std::sqrt(3.0) / 2 : spacing * spacing * spacing / std::sqrt(2.0);
}

template<int Dim>
std::vector<Vector<Dim>> latticePoints(const BoundBox<Dim>& box, double spacing, const Vector<Dim>& origin,
                                       LatticeType type)
{
    if (!box.finite()) throw FatalError("particle generation: the region is unbounded (intersect a half-space with a box)");
    if (!(spacing > 0)) throw FatalError("particle generation: spacing must be > 0");
    // Row pitch per direction and the basis of the unit cell.
    Vector<Dim> pitch = Vector<Dim>::Constant(spacing);
    std::vector<Vector<Dim>> basis{Vector<Dim>::Zero()};
    if (type == LatticeType::hexagonal)
    {
        if constexpr (Dim == 2)
        {
            pitch[1] = spacing * std::sqrt(3.0);  // two rows per cell
            basis.push_back(Vector<Dim>(0.5 * spacing, 0.5 * pitch[1]));
        }
        else
        {
            const double a = spacing * std::sqrt(2.0);  // cubic cell of the FCC lattice
            pitch.setConstant(a);
            basis.push_back(Vector<Dim>(0.5 * a, 0.5 * a, 0));
            basis.push_back(Vector<Dim>(0.5 * a, 0, 0.5 * a));
            basis.push_back(Vector<Dim>(0, 0.5 * a, 0.5 * a));
        }
    }
    std::array<long, Dim> lo, hi;
    double count = 1;
    for (int k = 0; k < Dim; ++k)
    {
        lo[k] = long(std::floor((box.min[k] - origin[k]) / pitch[k])) - 1;
        hi[k] = long(std::ceil((box.max[k] - origin[k]) / pitch[k])) + 1;
        count *= double(hi[k] - lo[k] + 1);
    }
    if (count * double(basis.size()) > 5e8)
        throw FatalError("particle generation: more than 5e8 lattice points; is the spacing in metres?");
    std::vector<Vector<Dim>> points;
    std::array<long, Dim> c = lo;
    while (true)
    {
        Vector<Dim> corner;
        for (int k = 0; k < Dim; ++k) corner[k] = origin[k] + double(c[k]) * pitch[k];
        for (const Vector<Dim>& b : basis)
        {
            Vector<Dim> x = corner + b;
            if (type == LatticeType::square) x.array() += 0.5 * spacing;
            if (((x.array() >= box.min.array()) && (x.array() <= box.max.array())).all()) points.push_back(x);
        }
        int k = 0;
        while (k < Dim && ++c[k] > hi[k])
        {
            c[k] = lo[k];
            ++k;
        }
        if (k == Dim) break;
    }
    return points;
}

template std::vector<Vector<2>> latticePoints<2>(const BoundBox<2>&, double, const Vector<2>&, LatticeType);
template std::vector<Vector<3>> latticePoints<3>(const BoundBox<3>&, double, const Vector<3>&, LatticeType);
template double latticeCellVolume<2>(double, LatticeType);
template double latticeCellVolume<3>(double, LatticeType);

}  // namespace sphdem
