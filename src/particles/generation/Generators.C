#include "Generators.H"
#include "error/FatalError.H"
#include "neighbours/CellList.H"
#include "primitives/NumberText.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace sphdem
{

template<int Dim>
std::vector<Vector<Dim>> fillShape(const Shape<Dim>& shape, double spacing, const Vector<Dim>& origin, LatticeType type)
{
    std::vector<Vector<Dim>> points;
    for (const Vector<Dim>& x : latticePoints(shape.bounds(), spacing, origin, type))
        if (shape.inside(x)) points.push_back(x);
    return points;
}

template<int Dim>
double sampledVolume(const Shape<Dim>& shape, double spacing)
{
    const BoundBox<Dim> box = shape.bounds();
    if (!box.finite()) return std::numeric_limits<double>::quiet_NaN();
    const double boxVolume = (box.max - box.min).prod();
    const double fine = std::max(spacing / 4, std::pow(boxVolume / 4e6, 1.0 / Dim));
    // Each cell counts the share of it on the inside, 1/2 - d/fine from the signed distance d of
    // its centre: exact where a face crosses it parallel to its sides, so that a box's volume is
    // not rounded to the sampling lattice.
    BoundBox<Dim> around = box;
    around.min.array() -= fine;
    around.max.array() += fine;
    double cells = 0;
    for (const Vector<Dim>& x : latticePoints(around, fine, around.min, LatticeType::square))
        cells += std::clamp(0.5 - shape.signedDistance(x) / fine, 0.0, 1.0);
    return cells * std::pow(fine, Dim);
}

template<int Dim>
WallPoints<Dim> wallLayers(const Shape<Dim>& shape, WallSide side, double thickness, double spacing,
                           const Vector<Dim>& origin, const std::function<bool(const Vector<Dim>&)>& keep)
{
    BoundBox<Dim> box = shape.bounds();
    if (side == WallSide::outside)
    {
        box.min.array() -= thickness;
        box.max.array() += thickness;
    }
    WallPoints<Dim> w;
    const double sign = side == WallSide::outside ? 1.0 : -1.0;  // distance measured into the solid
    for (const Vector<Dim>& x : latticePoints(box, spacing, origin, LatticeType::square))
    {
        const double d = sign * shape.signedDistance(x);
        if (d <= 0 || d > thickness) continue;
        if (keep && !keep(x)) continue;
        w.position.push_back(x);
        w.distance.push_back(d);
        // The fluid lies against the gradient of the solid-side distance.
        w.normal.push_back(-sign * shape.outwardNormal(x, 1e-4 * spacing));
    }
    return w;
}

template<int Dim>
GrainPoints<Dim> packGrains(const Shape<Dim>& shape, GrainPacking packing, double maxDiameter,
                            const std::function<double(std::mt19937_64&)>& diameter, long count, unsigned seed,
                            const Vector<Dim>& up, double pitch)
{
    std::mt19937_64 rng(seed);
    GrainPoints<Dim> g;
    const BoundBox<Dim> box = shape.bounds();
    if (!box.finite()) throw FatalError("grain region is unbounded (intersect a half-space with a box)");
    if (packing == GrainPacking::hexagonal)
    {
        // Sites of a close-packed lattice at the largest diameter (polydisperse grains never
        // overlap), anchored one radius inside the region's lower corner so that the first
        // grains rest on its walls; grains may touch the boundary.
        const Vector<Dim> anchor = box.min + Vector<Dim>::Constant(0.5 * maxDiameter);
        std::vector<Vector<Dim>> sites;
        for (const Vector<Dim>& x : latticePoints(box, pitch * maxDiameter, anchor, LatticeType::hexagonal))
            if (shape.signedDistance(x) <= -0.5 * maxDiameter * (1 - 1e-9)) sites.push_back(x);
        std::stable_sort(sites.begin(), sites.end(), [&](const Vector<Dim>& a, const Vector<Dim>& b) {
            return a.dot(up) < b.dot(up) - 1e-9 * maxDiameter;
        });
        if (count > 0)
        {
            if (long(sites.size()) < count)
                throw FatalError("the grain region holds " + std::to_string(sites.size()) + " grains of diameter "
                                 + numberText(maxDiameter) + " in a hexagonal pack, but count is "
                                 + std::to_string(count) + ": enlarge the region");
            sites.resize(std::size_t(count));
        }
        g.position = sites;
        for (std::size_t i = 0; i < sites.size(); ++i) g.diameter.push_back(diameter(rng));
        return g;
    }
    // Random sequential addition with a cell grid of the largest diameter for the overlap test.
    Domain<Dim> domain;
    domain.lower = box.min;
    domain.upper = box.max + Vector<Dim>::Constant(1e-12);
    CellList<Dim> cells;
    cells.build({}, maxDiameter, domain);
    std::vector<std::vector<std::size_t>> members(cells.nCells());
    std::uniform_real_distribution<double> unit(0, 1);
    const long target = count > 0 ? count : std::numeric_limits<long>::max();
    const long patience = 20000;  // consecutive failures that mean "the region is full"
    long failures = 0;
    while (long(g.position.size()) < target && failures < patience)
    {
        const double d = diameter(rng);
        Vector<Dim> x;
        for (int k = 0; k < Dim; ++k) x[k] = box.min[k] + unit(rng) * (box.max[k] - box.min[k]);
        bool ok = shape.signedDistance(x) <= -0.5 * d;
        if (ok)
            cells.forNeighbourCells(cells.cellCoordinates(x), [&](long c) {
                for (std::size_t j : members[std::size_t(c)])
                    if ((g.position[j] - x).norm() < 0.5 * (d + g.diameter[j])) ok = false;
            });
        if (!ok)
        {
            ++failures;
            continue;
        }
        failures = 0;
        members[std::size_t(cells.cellOf(x))].push_back(g.position.size());
        g.position.push_back(x);
        g.diameter.push_back(d);
    }
    if (count > 0 && long(g.position.size()) < count)
        throw FatalError("random packing placed only " + std::to_string(g.position.size()) + " of the " + std::to_string(count)
                         + " grains requested before the region was full: enlarge it or use packing hexagonal");
    return g;
}

template std::vector<Vector<2>> fillShape<2>(const Shape<2>&, double, const Vector<2>&, LatticeType);
template std::vector<Vector<3>> fillShape<3>(const Shape<3>&, double, const Vector<3>&, LatticeType);
template double sampledVolume<2>(const Shape<2>&, double);
template double sampledVolume<3>(const Shape<3>&, double);
template WallPoints<2> wallLayers<2>(const Shape<2>&, WallSide, double, double, const Vector<2>&, const std::function<bool(const Vector<2>&)>&);
template WallPoints<3> wallLayers<3>(const Shape<3>&, WallSide, double, double, const Vector<3>&, const std::function<bool(const Vector<3>&)>&);
template GrainPoints<2> packGrains<2>(const Shape<2>&, GrainPacking, double, const std::function<double(std::mt19937_64&)>&, long, unsigned, const Vector<2>&, double);
template GrainPoints<3> packGrains<3>(const Shape<3>&, GrainPacking, double, const std::function<double(std::mt19937_64&)>&, long, unsigned, const Vector<3>&, double);

}  // namespace sphdem
