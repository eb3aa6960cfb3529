#include "TriSurface.H"
#include "error/FatalError.H"

#include <vtkCellArray.h>
#include <vtkFeatureEdges.h>
#include <vtkIdList.h>
#include <vtkImplicitPolyDataDistance.h>
#include <vtkMassProperties.h>
#include <vtkPolyData.h>
#include <vtkReverseSense.h>
#include <vtkSTLReader.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTriangleFilter.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>

namespace sphdem
{

namespace fs = std::filesystem;

TriSurface::Defects TriSurface::inspect(vtkPolyData* surface)
{
    Defects d;
    vtkNew<vtkFeatureEdges> edges;
    edges->SetInputData(surface);
    edges->BoundaryEdgesOn();
    edges->NonManifoldEdgesOff();
    edges->FeatureEdgesOff();
    edges->ManifoldEdgesOff();
    edges->Update();
    d.openEdges = edges->GetOutput()->GetNumberOfLines();
    edges->BoundaryEdgesOff();
    edges->NonManifoldEdgesOn();
    edges->Update();
    d.nonManifoldEdges = edges->GetOutput()->GetNumberOfLines();
    // Two triangles that share an edge must run along it in opposite directions.
    std::map<std::pair<vtkIdType, vtkIdType>, int> directed;
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
    {
        surface->GetCellPoints(c, ids);
        const vtkIdType n = ids->GetNumberOfIds();
        for (vtkIdType k = 0; k < n; ++k) ++directed[{ids->GetId(k), ids->GetId((k + 1) % n)}];
    }
    for (const auto& [edge, count] : directed)
        if (count > 1) d.misorientedEdges += count - 1;
    return d;
}

fs::path surfaceFile(const Dictionary& dict, const fs::path& caseDir)
{
    const std::string name = dict.get<std::string>("file");
    const fs::path file = caseDir / "constant" / "triSurface" / name;
    if (!fs::exists(file))
        throw FatalError(dict.file(), dict.find("file")->line,
                         dict.where("file") + ": " + file.string() + " not found (surfaces go in constant/triSurface/)");
    return file;
}

namespace
{
// VTK takes a file whose first 256 bytes are 5% or more non-text (kwsys DetectFileType: text is
// 0x20-0x7F, tab, CR, LF) for binary STL and allocates the triangles its header announces before
// reading them: a damaged file asked for 6 GB (found by tests/fuzz). A binary file must hold the
// triangles it announces (84 + 50 n bytes); a count VTK reads as negative (2^31 and more) makes
// VTK count the triangles from the file's size instead, so it passes.
void refuseShortBinaryStl(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    char head[256];
    in.read(head, sizeof head);
    const std::streamsize n = in.gcount();
    std::streamsize binary = 0;
    for (std::streamsize i = 0; i < n; ++i)
    {
        const unsigned char c = static_cast<unsigned char>(head[i]);
        if ((c < 32 || c > 127) && c != '\n' && c != '\r' && c != '\t') ++binary;
    }
    if (20 * binary < n) return;  // text: VTK's ascii reader reads what is there
    const auto size = fs::file_size(file);
    std::uint32_t count = 0;
    if (n >= 84) std::memcpy(&count, head + 80, sizeof count);
    const std::uintmax_t needed = 84 + 50 * std::uintmax_t(count);
    if (n < 84 || (count < (1u << 31) && size < needed))
        throw FatalError(file.string(), 0, "a binary STL announcing " + std::to_string(count) + " triangles needs "
                                               + std::to_string(needed) + " bytes but the file has " + std::to_string(size)
                                               + " (truncated, or not an STL file?)");
}
}  // namespace

vtkSmartPointer<vtkPolyData> readSurfaceMesh(const fs::path& file, const SurfaceTransform& t)
{
    const std::string name = file.string();
    if (!fs::exists(file)) throw FatalError(name, 0, "surface file not found");
    refuseShortBinaryStl(file);
    vtkNew<vtkSTLReader> reader;
    reader->SetFileName(name.c_str());
    reader->MergingOn();  // shared vertices, so that edges connect triangles
    // VTK's own parse errors go to the log as noise; the checks below say what is wrong.
    const int warnings = vtkObject::GetGlobalWarningDisplay();
    vtkObject::GlobalWarningDisplayOff();
    reader->Update();
    vtkObject::SetGlobalWarningDisplay(warnings);
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(reader->GetOutputPort());
    triangles->Update();
    if (triangles->GetOutput()->GetNumberOfPolys() == 0) throw FatalError(name, 0, "holds no triangles (is it an STL file?)");

    vtkNew<vtkTransform> transform;
    transform->PostMultiply();
    transform->Scale(t.scale, t.scale, t.scale);
    transform->RotateWXYZ(t.rotationAngleDegrees, t.rotationAxis.x(), t.rotationAxis.y(), t.rotationAxis.z());
    transform->Translate(t.translate.x(), t.translate.y(), t.translate.z());
    vtkNew<vtkTransformPolyDataFilter> moved;
    moved->SetTransform(transform);
    moved->SetInputConnection(triangles->GetOutputPort());
    moved->Update();
    return moved->GetOutput();
}

SurfaceTransform readSurfaceTransform(const Dictionary& dict)
{
    SurfaceTransform t;
    t.scale = dict.getCheckedOrDefault<double>("scale", 1.0, [](double v) { return v > 0; }, "a scale factor > 0");
    t.translate = dict.getOrDefault<Vector3>("translate", Vector3::Zero());
    if (const Dictionary* r = dict.findDict("rotate"))
    {
        t.rotationAxis = r->get<Vector3>("axis");
        if (t.rotationAxis.norm() == 0)
            throw FatalError(r->file(), r->find("axis")->line, r->where("axis") + ": expected a non-zero axis");
        t.rotationAngleDegrees = r->get<double>("angle");
    }
    return t;
}

TriSurface::TriSurface(const fs::path& file, const SurfaceTransform& t)
{
    const std::string name = file.string();
    surface_ = readSurfaceMesh(file, t);
    nTriangles_ = surface_->GetNumberOfPolys();

    const Defects d = inspect(surface_);
    if (d.openEdges > 0 || d.nonManifoldEdges > 0)
        throw FatalError(name, 0, "the surface is not closed: " + std::to_string(d.openEdges) + " open edges and "
                                      + std::to_string(d.nonManifoldEdges)
                                      + " non-manifold edges; inside and outside need a watertight surface");
    if (d.misorientedEdges > 0)
        throw FatalError(name, 0, "inconsistent normals: on " + std::to_string(d.misorientedEdges)
                                      + " edges the two triangles are oriented against each other");

    vtkNew<vtkMassProperties> mass;
    mass->SetInputData(surface_);
    mass->Update();
    // vtkMassProperties returns |V|; the orientation follows from the signed divergence sum.
    double signedVolume = 0;
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < surface_->GetNumberOfCells(); ++c)
    {
        surface_->GetCellPoints(c, ids);
        double a[3], b[3], p[3];
        surface_->GetPoint(ids->GetId(0), a);
        surface_->GetPoint(ids->GetId(1), b);
        surface_->GetPoint(ids->GetId(2), p);
        signedVolume += (a[0] * (b[1] * p[2] - b[2] * p[1]) - a[1] * (b[0] * p[2] - b[2] * p[0])
                         + a[2] * (b[0] * p[1] - b[1] * p[0])) / 6;
    }
    if (signedVolume < 0)
    {
        vtkNew<vtkReverseSense> reverse;
        reverse->SetInputData(surface_);
        reverse->ReverseCellsOn();
        reverse->Update();
        surface_ = reverse->GetOutput();
    }
    volume_ = mass->GetVolume();

    distance_ = vtkSmartPointer<vtkImplicitPolyDataDistance>::New();
    distance_->SetInput(surface_);
    double b[6];
    surface_->GetBounds(b);
    lower_ = Vector3(b[0], b[2], b[4]);
    upper_ = Vector3(b[1], b[3], b[5]);
}

TriSurface::~TriSurface() = default;

double TriSurface::signedDistance(const Vector3& x) const
{
    double p[3] = {x.x(), x.y(), x.z()};
    return distance_->EvaluateFunction(p);
}

}  // namespace sphdem
