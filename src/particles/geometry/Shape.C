#include "Shape.H"
#include "TriSurface.H"
#include "error/FatalError.H"
#include "runTimeSelection/RunTimeSelection.H"
#include "primitives/NumberText.H"

#include <cmath>

namespace sphdem
{

namespace fs = std::filesystem;

template<int Dim>
Vector<Dim> Shape<Dim>::outwardNormal(const Vector<Dim>& x, double step) const
{
    Vector<Dim> g;
    for (int k = 0; k < Dim; ++k)
    {
        Vector<Dim> e = Vector<Dim>::Zero();
        e[k] = step;
        g[k] = signedDistance(x + e) - signedDistance(x - e);
    }
    const double n = g.norm();
    return n > 0 ? Vector<Dim>(g / n) : Vector<Dim>::Zero();
}

namespace
{

constexpr double infinity = std::numeric_limits<double>::infinity();

template<int Dim>
class Box : public Shape<Dim>
{
public:
    Box(const Vector<Dim>& lo, const Vector<Dim>& hi) : lo_(lo), hi_(hi) {}
    double signedDistance(const Vector<Dim>& x) const override
    {
        const Vector<Dim> q = (x - 0.5 * (lo_ + hi_)).cwiseAbs() - 0.5 * (hi_ - lo_);
        return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    BoundBox<Dim> bounds() const override { return {lo_, hi_}; }

private:
    Vector<Dim> lo_, hi_;
};

template<int Dim>
class Sphere : public Shape<Dim>
{
public:
    Sphere(const Vector<Dim>& c, double r) : c_(c), r_(r) {}
    double signedDistance(const Vector<Dim>& x) const override { return (x - c_).norm() - r_; }
    BoundBox<Dim> bounds() const override
    {
        return {c_ - Vector<Dim>::Constant(r_), c_ + Vector<Dim>::Constant(r_)};
    }

private:
    Vector<Dim> c_;
    double r_;
};

// A capped cylinder from p1 to p2; in 2D its cross-section in the plane (a rectangle).
template<int Dim>
class Cylinder : public Shape<Dim>
{
public:
    Cylinder(const Vector<Dim>& p1, const Vector<Dim>& p2, double r)
        : p1_(p1), p2_(p2), axis_((p2 - p1).normalized()), length_((p2 - p1).norm()), r_(r)
    {}
    double signedDistance(const Vector<Dim>& x) const override
    {
        const Vector<Dim> pa = x - p1_;
        const double along = pa.dot(axis_);
        const double radial = (pa - along * axis_).norm() - r_;
        const double axial = std::max(-along, along - length_);
        return std::min(std::max(radial, axial), 0.0) + std::hypot(std::max(radial, 0.0), std::max(axial, 0.0));
    }
    BoundBox<Dim> bounds() const override
    {
        const Vector<Dim> pad = Vector<Dim>::Constant(r_);
        return {p1_.cwiseMin(p2_) - pad, p1_.cwiseMax(p2_) + pad};
    }

private:
    Vector<Dim> p1_, p2_, axis_;
    double length_, r_;
};

// Inside is where (x - point) . normal < 0: the normal points out of the region.
template<int Dim>
class HalfSpace : public Shape<Dim>
{
public:
    HalfSpace(const Vector<Dim>& p, const Vector<Dim>& n) : p_(p), n_(n.normalized()) {}
    double signedDistance(const Vector<Dim>& x) const override { return (x - p_).dot(n_); }
    BoundBox<Dim> bounds() const override
    {
        return {Vector<Dim>::Constant(-infinity), Vector<Dim>::Constant(infinity)};
    }

private:
    Vector<Dim> p_, n_;
};

template<int Dim>
class Surface : public Shape<Dim>
{
public:
    Surface(std::shared_ptr<TriSurface> s, double z0) : surface_(std::move(s)), z0_(z0) {}
    double signedDistance(const Vector<Dim>& x) const override
    {
        if constexpr (Dim == 3) return surface_->signedDistance(x);
        else return surface_->signedDistance(Vector3(x[0], x[1], z0_));
    }
    BoundBox<Dim> bounds() const override
    {
        return {surface_->lower().template head<Dim>(), surface_->upper().template head<Dim>()};
    }

private:
    std::shared_ptr<TriSurface> surface_;
    double z0_;
};

enum class Combination { unite, intersect, subtract };

template<int Dim>
class Combined : public Shape<Dim>
{
public:
    Combined(Combination how, std::vector<std::unique_ptr<Shape<Dim>>> parts) : how_(how), parts_(std::move(parts)) {}
    double signedDistance(const Vector<Dim>& x) const override
    {
        double d = parts_[0]->signedDistance(x);
        for (std::size_t i = 1; i < parts_.size(); ++i)
        {
            const double e = parts_[i]->signedDistance(x);
            switch (how_)
            {
                case Combination::unite: d = std::min(d, e); break;
                case Combination::intersect: d = std::max(d, e); break;
                case Combination::subtract: d = std::max(d, -e); break;
            }
        }
        return d;
    }
    BoundBox<Dim> bounds() const override
    {
        BoundBox<Dim> b = parts_[0]->bounds();
        if (how_ == Combination::subtract) return b;
        for (std::size_t i = 1; i < parts_.size(); ++i)
        {
            if (how_ == Combination::unite) b.add(parts_[i]->bounds());
            else b.intersect(parts_[i]->bounds());
        }
        return b;
    }

private:
    Combination how_;
    std::vector<std::unique_ptr<Shape<Dim>>> parts_;
};

const auto positive = [](double v) { return v > 0; };

template<int Dim>
std::vector<std::unique_ptr<Shape<Dim>>> readShapes(const Dictionary& dict, const std::string& key, const fs::path& caseDir)
{
    const Dictionary& list = dict.subDict(key);
    std::vector<std::unique_ptr<Shape<Dim>>> shapes;
    for (const Entry& e : list.entries())
    {
        if (!e.isDict())
            throw FatalError(e.file, e.line, list.where(e.keyword()) + ": expected a shape sub-dictionary '" + e.keyword() + " { type ...; }'");
        shapes.push_back(readShape<Dim>(e.dict(), caseDir));
    }
    if (shapes.empty()) throw FatalError(list.file(), list.line(), dict.where(key) + ": expected at least one shape");
    return shapes;
}


}  // namespace

const std::vector<std::string>& shapeTypes()
{
    static const std::vector<std::string> types{"box", "sphere", "disk", "cylinder", "halfSpace", "stl",
                                                "union", "intersection", "difference"};
    return types;
}

template<int Dim>
std::unique_ptr<Shape<Dim>> readShape(const Dictionary& dict, const fs::path& caseDir)
{
    const std::string type = dict.get<std::string>("type");
    if (type == "box")
    {
        const Vector<Dim> lo = dict.get<Vector<Dim>>("min"), hi = dict.get<Vector<Dim>>("max");
        if (!((hi - lo).array() > 0).all())
            throw FatalError(dict.file(), dict.find("max")->line, dict.where("max") + ": expected max > min in every direction");
        return std::make_unique<Box<Dim>>(lo, hi);
    }
    if (type == "sphere" || type == "disk")
    {
        if (type == "disk" && Dim == 3)
            throw FatalError(dict.file(), dict.find("type")->line, dict.where("type") + ": a disk is 2D; in 3D use cylinder");
        return std::make_unique<Sphere<Dim>>(dict.get<Vector<Dim>>("centre"),
                                             dict.getChecked<double>("radius", positive, "a radius > 0"));
    }
    if (type == "cylinder")
    {
        const Vector<Dim> p1 = dict.get<Vector<Dim>>("point1"), p2 = dict.get<Vector<Dim>>("point2");
        if ((p2 - p1).norm() == 0)
            throw FatalError(dict.file(), dict.find("point2")->line, dict.where("point2") + ": expected point2 != point1");
        return std::make_unique<Cylinder<Dim>>(p1, p2, dict.getChecked<double>("radius", positive, "a radius > 0"));
    }
    if (type == "halfSpace")
    {
        const Vector<Dim> n = dict.get<Vector<Dim>>("normal");
        if (n.norm() == 0) throw FatalError(dict.file(), dict.find("normal")->line, dict.where("normal") + ": expected a non-zero normal");
        return std::make_unique<HalfSpace<Dim>>(dict.get<Vector<Dim>>("point"), n);
    }
    if (type == "stl")
    {
        const fs::path file = surfaceFile(dict, caseDir);
        auto surface = std::make_shared<TriSurface>(file, readSurfaceTransform(dict));
        // In 2D the surface is cut by the plane z = z0 (by default the middle of its extent).
        const double z0 = dict.getOrDefault<double>("z0", 0.5 * (surface->lower().z() + surface->upper().z()));
        if (Dim == 2 && (z0 <= surface->lower().z() || z0 >= surface->upper().z()))
            throw FatalError(dict.file(), dict.find("z0") ? dict.find("z0")->line : 0,
                             dict.where("z0") + ": the plane z = " + numberText(z0) + " does not cut " + file.string());
        return std::make_unique<Surface<Dim>>(std::move(surface), z0);
    }
    if (type == "union" || type == "intersection")
        return std::make_unique<Combined<Dim>>(type == "union" ? Combination::unite : Combination::intersect,
                                               readShapes<Dim>(dict, "shapes", caseDir));
    if (type == "difference")
    {
        std::vector<std::unique_ptr<Shape<Dim>>> parts;
        parts.push_back(readShape<Dim>(dict.subDict("base"), caseDir));
        for (auto& s : readShapes<Dim>(dict, "subtract", caseDir)) parts.push_back(std::move(s));
        return std::make_unique<Combined<Dim>>(Combination::subtract, std::move(parts));
    }
    const Entry* e = dict.find("type");
    unknownSelection("shape", type, shapeTypes(), e->file, e->line, dict.where("type"));
}

template class Shape<2>;
template class Shape<3>;
template std::unique_ptr<Shape<2>> readShape<2>(const Dictionary&, const fs::path&);
template std::unique_ptr<Shape<3>> readShape<3>(const Dictionary&, const fs::path&);

}  // namespace sphdem
