#pragma once
// A closed triangulated surface from an STL file (ascii or binary, read by VTK), checked before
// use: it must exist, hold triangles, be watertight (no open or non-manifold edges) and be
// consistently oriented; an inward-oriented surface is turned outward. Optional scale, rotation
// and translation as OpenFOAM's surfaceTransformPoints offers. Signed distance through VTK's
// vtkImplicitPolyDataDistance (negative inside).

#include "dictionary/Dictionary.H"
#include "primitives/Vector.H"

#include <vtkSmartPointer.h>

#include <filesystem>
#include <string>

class vtkPolyData;
class vtkImplicitPolyDataDistance;

namespace sphdem
{

struct SurfaceTransform
{
    double scale = 1;
    Vector3 rotationAxis = Vector3(0, 0, 1);
    double rotationAngleDegrees = 0;
    Vector3 translate = Vector3::Zero();
};

// scale, rotate { axis; angle; } and translate entries of a surface dictionary (all optional).
SurfaceTransform readSurfaceTransform(const Dictionary& dict);

// <caseDir>/constant/triSurface/<file> of the entry `file`; a missing file is an error at that entry.
std::filesystem::path surfaceFile(const Dictionary& dict, const std::filesystem::path& caseDir);

// The triangles of an STL file (ascii or binary), vertices merged, transformed; no closedness
// check (walls may be open surfaces). FatalError if missing or without triangles.
vtkSmartPointer<vtkPolyData> readSurfaceMesh(const std::filesystem::path& file, const SurfaceTransform& transform);

class TriSurface
{
public:
    // Reads and validates; FatalError names the file and what is wrong with it.
    TriSurface(const std::filesystem::path& file, const SurfaceTransform& transform);
    ~TriSurface();

    double signedDistance(const Vector3& x) const;
    Vector3 lower() const { return lower_; }
    Vector3 upper() const { return upper_; }
    double volume() const { return volume_; }
    long nTriangles() const { return nTriangles_; }

    // Counts of the checks (for tests and messages).
    struct Defects
    {
        long openEdges = 0, nonManifoldEdges = 0, misorientedEdges = 0;
    };
    static Defects inspect(vtkPolyData* surface);

private:
    vtkSmartPointer<vtkPolyData> surface_;
    vtkSmartPointer<vtkImplicitPolyDataDistance> distance_;
    Vector3 lower_, upper_;
    double volume_ = 0;
    long nTriangles_ = 0;
};

}  // namespace sphdem
