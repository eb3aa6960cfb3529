#include "TriSurfaceWall.H"

#include "ClosestPoint.H"
#include "error/FatalError.H"
#include "geometry/TriSurface.H"
#include "primitives/NumberText.H"

#include <vtkCellArray.h>
#include <vtkCutter.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

namespace sphdem
{

namespace fs = std::filesystem;

namespace
{

// 3D: the surface's points and triangles (degenerate slivers skipped: their edges belong to the
// neighbours), each edge once with every triangle's edge ids, and the triangles' unit normals.
void readTriangles(vtkPolyData& surface, std::vector<Vector3>& points, std::vector<std::array<unsigned, 3>>& elements,
                   std::vector<std::array<long, 3>>& elementEdges, std::vector<std::array<unsigned, 2>>& edges,
                   std::vector<Vector3>& normals)
{
    for (vtkIdType p = 0; p < surface.GetNumberOfPoints(); ++p)
    {
        double q[3];
        surface.GetPoint(p, q);
        points.emplace_back(q[0], q[1], q[2]);
    }
    vtkNew<vtkIdList> ids;
    std::map<std::pair<unsigned, unsigned>, long> edgeIds;
    for (vtkIdType c = 0; c < surface.GetNumberOfCells(); ++c)
    {
        surface.GetCellPoints(c, ids);
        if (ids->GetNumberOfIds() != 3) continue;
        const std::array<unsigned, 3> t{unsigned(ids->GetId(0)), unsigned(ids->GetId(1)), unsigned(ids->GetId(2))};
        const Vector3 n = (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]);
        if (n.norm() == 0) continue;
        std::array<long, 3> te;
        for (int k = 0; k < 3; ++k)
        {
            const auto key = std::minmax(t[k], t[(k + 1) % 3]);
            const auto [it, added] = edgeIds.emplace(std::pair<unsigned, unsigned>(key.first, key.second), long(edges.size()));
            if (added) edges.push_back({key.first, key.second});
            te[k] = it->second;
        }
        elements.push_back(t);
        elementEdges.push_back(te);
        normals.push_back(n.normalized());
    }
}

// 2D: the section of the surface by the plane z = z0: its points and segments (zero-length ones
// skipped), with their unit normals in the plane.
void readSection(vtkPolyData& surface, double z0, std::vector<Vector2>& points, std::vector<std::array<unsigned, 2>>& elements,
                 std::vector<Vector2>& normals)
{
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(0, 0, z0);
    plane->SetNormal(0, 0, 1);
    vtkNew<vtkCutter> cutter;
    cutter->SetCutFunction(plane);
    cutter->SetInputData(&surface);
    cutter->Update();
    vtkPolyData* section = cutter->GetOutput();
    for (vtkIdType p = 0; p < section->GetNumberOfPoints(); ++p)
    {
        double q[3];
        section->GetPoint(p, q);
        points.emplace_back(q[0], q[1]);
    }
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < section->GetNumberOfCells(); ++c)
    {
        section->GetCellPoints(c, ids);
        for (vtkIdType k = 0; k + 1 < ids->GetNumberOfIds(); ++k)
        {
            const unsigned a = unsigned(ids->GetId(k)), b = unsigned(ids->GetId(k + 1));
            const Vector2 d = points[b] - points[a];
            if (d.norm() == 0) continue;
            elements.push_back({a, b});
            normals.push_back(Vector2(-d.y(), d.x()).normalized());
        }
    }
}

}  // namespace

template<int Dim>
TriSurfaceWall<Dim>::TriSurfaceWall(const std::string& name, const Dictionary& dict, const fs::path& caseDir)
    : Wall<Dim>(name, dict)
{
    dict.warnUnknownKeys({"type", "file", "scale", "rotate", "translate", "z0", "motion", "grainWall"});
    const fs::path file = surfaceFile(dict, caseDir);
    file_ = file.filename().string();
    vtkSmartPointer<vtkPolyData> surface = readSurfaceMesh(file, readSurfaceTransform(dict));
    if constexpr (Dim == 3) readTriangles(*surface, points_, elements_, elementEdges_, edges_, elementNormals_);
    else
    {
        // The section of the surface in the plane of the 2D case: at z0, by default the middle of
        // the surface's z extent (as createParticles cuts STL shapes).
        double b[6];
        surface->GetBounds(b);
        const double z0 = dict.getOrDefault<double>("z0", 0.5 * (b[4] + b[5]));
        readSection(*surface, z0, points_, elements_, elementNormals_);
        if (elements_.empty())
            throw FatalError(file.string(), 0, "the surface does not cross the plane z = " + numberText(z0)
                                               + " of the 2D case (set z0, translate it, or check its units with 'scale')");
    }
}

template<int Dim>
std::string TriSurfaceWall<Dim>::describe() const
{
    std::ostringstream os;
    os << "surface " << file_ << ", " << elements_.size() << (Dim == 3 ? " triangles" : " segments in the plane of the case");
    return os.str();
}

template<int Dim>
long TriSurfaceWall<Dim>::cellOf(const Vector<Dim>& x) const
{
    long index = 0, stride = 1;
    for (int k = 0; k < Dim; ++k)
    {
        const long c = long(std::floor((x[k] - gridMin_[k]) / cell_));
        if (c < 0 || c >= nCells_[k]) return -1;
        index += c * stride;
        stride *= nCells_[k];
    }
    return index;
}

template<int Dim>
void TriSurfaceWall<Dim>::buildGrid(double reach) const
{
    reach_ = reach;
    Vector<Dim> lo = Vector<Dim>::Constant(1e300), hi = Vector<Dim>::Constant(-1e300);
    for (const auto& p : points_) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    gridMin_ = lo.array() - reach;
    const Vector<Dim> extent = (hi - lo).array() + 2 * reach;
    // Cells of about the reach, but not more than ~4 million of them.
    cell_ = std::max(reach, std::pow(extent.prod() / 4e6, 1.0 / Dim));
    long total = 1;
    for (int k = 0; k < Dim; ++k) total *= (nCells_[k] = std::max(1L, long(std::ceil(extent[k] / cell_))));
    std::vector<std::vector<unsigned>> lists(total);
    for (unsigned e = 0; e < elements_.size(); ++e)
    {
        Vector<Dim> a = Vector<Dim>::Constant(1e300), b = Vector<Dim>::Constant(-1e300);
        for (unsigned v : elements_[e]) a = a.cwiseMin(points_[v]), b = b.cwiseMax(points_[v]);
        std::array<long, Dim> c0, c1;
        for (int k = 0; k < Dim; ++k)
        {
            c0[k] = std::clamp(long(std::floor((a[k] - reach - gridMin_[k]) / cell_)), 0L, nCells_[k] - 1);
            c1[k] = std::clamp(long(std::floor((b[k] + reach - gridMin_[k]) / cell_)), 0L, nCells_[k] - 1);
        }
        std::array<long, Dim> c = c0;
        while (true)
        {
            long index = 0, stride = 1;
            for (int k = 0; k < Dim; ++k) index += c[k] * stride, stride *= nCells_[k];
            lists[index].push_back(e);
            int k = 0;
            while (k < Dim && ++c[k] > c1[k]) c[k] = c0[k], ++k;
            if (k == Dim) break;
        }
    }
    cellStart_.assign(1, 0);
    cellElements_.clear();
    for (const auto& l : lists)
    {
        cellElements_.insert(cellElements_.end(), l.begin(), l.end());
        cellStart_.push_back(unsigned(cellElements_.size()));
    }
}

template<int Dim>
void TriSurfaceWall<Dim>::collectAtRest(const std::vector<Vector<Dim>>& x, const std::vector<double>& r,
                                        const Vector<Dim>& shift, double margin, std::vector<WallContact<Dim>>& out) const
{
    if (x.empty()) return;
    const double reach = *std::max_element(r.begin(), r.end()) + margin;
    if (reach > reach_) buildGrid(1.5 * reach);  // with room for the margins of later steps
    const long nFaces = long(elements_.size()), nEdges = long(edges_.size());
    std::vector<Candidate>& found = found_;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        const Vector<Dim> p = x[i] - shift;
        const long cell = cellOf(p);
        if (cell < 0) continue;
        found.clear();
        for (unsigned k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k)
        {
            const unsigned e = cellElements_[k];
            const auto& v = elements_[e];
            ClosestPoint<Vector<Dim>> q;
            if constexpr (Dim == 3) q = closestOnTriangle(p, points_[v[0]], points_[v[1]], points_[v[2]]);
            else q = closestOnSegment(p, points_[v[0]], points_[v[1]]);
            const Vector<Dim> d = q.point - p;
            const double dist = d.norm();
            if (dist >= r[i] + margin) continue;
            Candidate c{0, 0, e, dist > 0 ? Vector<Dim>(d / dist) : Vector<Dim>(-elementNormals_[e]), r[i] - dist};
            if (q.feature.kind == ClosestFeature::face) c.feature = e;
            else if (q.feature.kind == ClosestFeature::vertex) c.feature = nFaces + nEdges + v[q.feature.index], c.rank = 2;
            else if constexpr (Dim == 3) c.feature = nFaces + elementEdges_[e][q.feature.index], c.rank = 1;
            found.push_back(c);
        }
        // A total order (the element breaks ties: an edge is found from both its triangles), so
        // the contacts do not depend on the order the grid lists the elements in; a restart,
        // which builds the grid anew, then continues bit for bit.
        std::sort(found.begin(), found.end(), [](const Candidate& a, const Candidate& b)
                  { return std::tie(a.rank, b.overlap, a.feature, a.element) < std::tie(b.rank, a.overlap, b.feature, b.element); });
        std::size_t kept = 0;  // found[0 .. kept) are the accepted contacts
        for (std::size_t k = 0; k < found.size(); ++k)
        {
            const Candidate& c = found[k];
            bool covered = false;
            for (std::size_t a = 0; a < kept && !covered; ++a)
            {
                const Candidate& o = found[a];
                // The same feature, or the same direction to the surface: near a vertex of a
                // flat mesh (whose single-precision STL coordinates are off by 1e-10 m) several
                // edges and the vertex are all nearly closest, and they are one contact.
                covered |= o.feature == c.feature || o.normal.dot(c.normal) > 1 - 1e-8;
                if (c.rank == 1)  // an edge is covered by a touching face that holds it
                {
                    if constexpr (Dim == 3)
                        for (long edge : elementEdges_[o.element]) covered |= o.rank == 0 && nFaces + edge == c.feature;
                }
                else if (c.rank == 2)  // a vertex is covered by a touching face or edge that holds it
                {
                    const long vertex = c.feature - nFaces - nEdges;
                    if (o.rank == 0)
                        for (unsigned v : elements_[o.element]) covered |= long(v) == vertex;
                    else if (o.rank == 1)
                    {
                        if constexpr (Dim == 3)
                            for (unsigned v : edges_[o.feature - nFaces]) covered |= long(v) == vertex;
                    }
                }
            }
            if (!covered) found[kept++] = c;
        }
        for (std::size_t k = 0; k < kept; ++k) out.push_back({unsigned(i), found[k].feature, found[k].normal, found[k].overlap});
    }
}

template class TriSurfaceWall<2>;
template class TriSurfaceWall<3>;

addToRunTimeSelectionTable(Wall<2>::Table, "triSurfaceMesh", &Wall<2>::Table::construct<TriSurfaceWall<2>>)
addToRunTimeSelectionTable(Wall<3>::Table, "triSurfaceMesh", &Wall<3>::Table::construct<TriSurfaceWall<3>>)

}  // namespace sphdem
