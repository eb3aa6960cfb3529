#pragma once
// Geometry for particle generation: shapes described by a signed distance (negative inside),
// combined by union, intersection and difference. The signed distance also gives wall particles
// their distance to the true surface and the surface normal (its gradient).

#include "dictionary/Dictionary.H"
#include "primitives/Vector.H"

#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace sphdem
{

template<int Dim>
struct BoundBox
{
    Vector<Dim> min = Vector<Dim>::Constant(std::numeric_limits<double>::infinity());
    Vector<Dim> max = Vector<Dim>::Constant(-std::numeric_limits<double>::infinity());
    bool finite() const { return min.allFinite() && max.allFinite() && (max.array() >= min.array()).all(); }
    void add(const BoundBox& b)
    {
        min = min.cwiseMin(b.min);
        max = max.cwiseMax(b.max);
    }
    void intersect(const BoundBox& b)
    {
        min = min.cwiseMax(b.min);
        max = max.cwiseMin(b.max);
    }
};

template<int Dim>
class Shape
{
public:
    virtual ~Shape() = default;
    // Signed distance to the surface: < 0 inside, > 0 outside. Exact for the primitives; for
    // combinations the sign is exact and the magnitude is a bound (as usual for CSG distances).
    virtual double signedDistance(const Vector<Dim>& x) const = 0;
    // A box that contains the inside (infinite for a half-space).
    virtual BoundBox<Dim> bounds() const = 0;

    bool inside(const Vector<Dim>& x) const { return signedDistance(x) < 0; }
    // Outward unit normal of the nearest surface: the gradient of the signed distance.
    Vector<Dim> outwardNormal(const Vector<Dim>& x, double step) const;
};

// Builds a shape from a dictionary ("type box; min (..); max (..);" and so on). STL files are
// looked up in <case>/constant/triSurface. Errors name the file, the entry and the valid types.
template<int Dim>
std::unique_ptr<Shape<Dim>> readShape(const Dictionary& dict, const std::filesystem::path& caseDir);

// The shape types readShape knows, for messages and documentation.
const std::vector<std::string>& shapeTypes();

extern template class Shape<2>;
extern template class Shape<3>;
extern template std::unique_ptr<Shape<2>> readShape<2>(const Dictionary&, const std::filesystem::path&);
extern template std::unique_ptr<Shape<3>> readShape<3>(const Dictionary&, const std::filesystem::path&);

}  // namespace sphdem
