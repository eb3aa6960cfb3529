// Shapes and STL surfaces: lattice fills against exact volumes, signed distances, the checks
// that refuse broken STL files, and the surface transform.

#include "generation/Generators.H"
#include "geometry/TriSurface.H"
#include "testHelpers.H"

#include <gtest/gtest.h>

#include <vtkNew.h>
#include <vtkSTLWriter.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>

#include <cstdint>
#include <fstream>

using namespace sphdem;
using sphdem::test::errorOf;
namespace fs = std::filesystem;

namespace
{

template<int Dim>
std::unique_ptr<Shape<Dim>> shape(const std::string& text, const fs::path& caseDir = ".")
{
    return readShape<Dim>(Dictionary::parse(text, "createParticlesDict"), caseDir);
}

template<int Dim>
double filledVolume(const Shape<Dim>& s, double dx)
{
    return double(fillShape(s, dx, Vector<Dim>(Vector<Dim>::Zero()), LatticeType::square).size()) * std::pow(dx, Dim);
}

// An ascii STL of the unit cube scaled by `size`, optionally without its top face (two
// triangles) or with one triangle turned over.
void writeCube(const fs::path& file, double size, bool dropTop = false, bool flipOne = false)
{
    const double v[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    // Outward-oriented (counter-clockwise seen from outside).
    int tri[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                      {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
    if (flipOne) std::swap(tri[5][1], tri[5][2]);
    fs::create_directories(file.parent_path());
    std::ofstream os(file);
    os << "solid cube\n";
    for (int t = 0; t < 12; ++t)
    {
        if (dropTop && (t == 2 || t == 3)) continue;
        os << " facet normal 0 0 0\n  outer loop\n";
        for (int k = 0; k < 3; ++k)
            os << "   vertex " << v[tri[t][k]][0] * size << ' ' << v[tri[t][k]][1] * size << ' ' << v[tri[t][k]][2] * size << '\n';
        os << "  endloop\n endfacet\n";
    }
    os << "endsolid cube\n";
}

void writeBinarySphere(const fs::path& file, double radius, int resolution)
{
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(radius);
    sphere->SetThetaResolution(resolution);
    sphere->SetPhiResolution(resolution);
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkSTLWriter> writer;
    writer->SetInputConnection(triangles->GetOutputPort());
    writer->SetFileTypeToBinary();
    fs::create_directories(file.parent_path());
    writer->SetFileName(file.c_str());
    writer->Write();
}

}  // namespace

TEST(Shapes, boxesOnLatticePlanesAreFilledExactly)
{
    const double dx = 0.01;
    // Faces on lattice planes: the count is exact, so the volume matches to round-off.
    EXPECT_NEAR(filledVolume(*shape<2>("type box; min (0 0); max (1 0.5);"), dx), 0.5, 1e-12);
    EXPECT_NEAR(filledVolume(*shape<3>("type box; min (0 0 0); max (0.3 0.2 0.1);"), dx), 0.006, 1e-15);
}

// Curved shapes: a lattice count errs by far less than one layer of particles over the surface
// (area * dx); 5% of that layer is a bound a misplaced or doubled layer breaks by 20 times.
TEST(Shapes, curvedShapesMatchTheirVolumeWithinTheLatticeError)
{
    const double dx = 0.01, r = 0.2;
    const double disk = filledVolume(*shape<2>("type disk; centre (0.013 0.007); radius 0.2;"), dx);
    EXPECT_NEAR(disk, M_PI * r * r, 0.05 * 2 * M_PI * r * dx);
    const double sphere = filledVolume(*shape<3>("type sphere; centre (0.013 0.007 0.002); radius 0.2;"), dx);
    EXPECT_NEAR(sphere, 4.0 / 3 * M_PI * r * r * r, 0.05 * 4 * M_PI * r * r * dx);
    const double cylinder = filledVolume(*shape<3>("type cylinder; point1 (0 0 0); point2 (0.1 0.2 0.3); radius 0.1;"), dx);
    const double L = std::sqrt(0.14);
    EXPECT_NEAR(cylinder, M_PI * 0.01 * L, 0.05 * (2 * M_PI * 0.1 * L + 2 * M_PI * 0.01) * dx);
    // In 2D a cylinder is its cross-section: a rectangle 2r wide.
    const double band = filledVolume(*shape<2>("type cylinder; point1 (0 0); point2 (0.5 0); radius 0.1;"), dx);
    EXPECT_NEAR(band, 0.5 * 0.2, 1e-12);
}

TEST(Shapes, combinations)
{
    const double dx = 0.01;
    const auto s = shape<2>(R"d(type difference; base { type box; min (0 0); max (1 1); }
        subtract { hole { type disk; centre (0.5 0.5); radius 0.2; } })d");
    const double hole = filledVolume(*shape<2>("type disk; centre (0.5 0.5); radius 0.2;"), dx);
    EXPECT_NEAR(filledVolume(*s, dx), 1 - hole, 1e-12);
    const auto u = shape<2>(R"d(type union; shapes { a { type box; min (0 0); max (0.5 0.5); } b { type box; min (0.25 0.25); max (1 1); } })d");
    EXPECT_NEAR(filledVolume(*u, dx), 0.25 + 0.5625 - 0.0625, 1e-12);
    const auto i = shape<2>(R"d(type intersection; shapes { a { type box; min (-1 -1); max (1 1); } b { type halfSpace; point (0 0.5); normal (0 1); } })d");
    EXPECT_NEAR(filledVolume(*i, dx), 3.0, 1e-12);
    // Signed distances are exact for the primitives.
    const auto box = shape<3>("type box; min (0 0 0); max (1 1 1);");
    EXPECT_DOUBLE_EQ(box->signedDistance(Vector3(0.5, 0.5, 0.5)), -0.5);
    EXPECT_DOUBLE_EQ(box->signedDistance(Vector3(2, 1, 0.5)), 1.0);
    EXPECT_NEAR(box->signedDistance(Vector3(2, 2, 0.5)), std::sqrt(2.0), 1e-15);
}

TEST(Shapes, badShapeInputNamesTheEntry)
{
    std::string e = errorOf([] { shape<2>("type cube; min (0 0); max (1 1);"); });
    EXPECT_NE(e.find("Unknown shape type 'cube'"), std::string::npos) << e;
    EXPECT_NE(e.find("(box sphere disk cylinder halfSpace stl union intersection difference)"), std::string::npos) << e;
    e = errorOf([] { shape<2>("type box; min (0 0);\nmax (1 -1);"); });
    EXPECT_NE(e.find("createParticlesDict:2: entry 'max': expected max > min"), std::string::npos) << e;
    e = errorOf([] { shape<2>("type box; min (0 0 0); max (1 1 1);"); });
    EXPECT_NE(e.find("expected a vector of 2 components, found more"), std::string::npos) << e;
    e = errorOf([] { shape<3>("type sphere; centre (0 0 0); radius -1;"); });
    EXPECT_NE(e.find("entry 'radius': expected a radius > 0, found -1"), std::string::npos) << e;
    e = errorOf([] { shape<3>("type disk; centre (0 0 0); radius 1;"); });
    EXPECT_NE(e.find("a disk is 2D"), std::string::npos) << e;
}

TEST(Shapes, stlCubeAndSphereFillTheirVolume)
{
    const fs::path dir = sphdem::test::scratchDirectory("stl");
    writeCube(dir / "constant" / "triSurface" / "cube.stl", 0.2);
    writeBinarySphere(dir / "constant" / "triSurface" / "sphere.stl", 0.2, 64);
    const double dx = 0.01;
    // Cube faces on lattice planes: exact.
    EXPECT_NEAR(filledVolume(*shape<3>("type stl; file \"cube.stl\";", dir), dx), 0.008, 1e-15);
    // The triangulated sphere (64 x 64) encloses slightly less than the true sphere: compare with
    // the mesh's own volume within the lattice error, and with 4/3 pi r^3 within the mesh error (1%).
    const TriSurface mesh(dir / "constant" / "triSurface" / "sphere.stl", SurfaceTransform{});
    const double filled = filledVolume(*shape<3>("type stl; file \"sphere.stl\";", dir), dx);
    EXPECT_NEAR(filled, mesh.volume(), 0.05 * 4 * M_PI * 0.04 * dx);
    EXPECT_NEAR(mesh.volume(), 4.0 / 3 * M_PI * 0.008, 0.01 * 4.0 / 3 * M_PI * 0.008);
    // In 2D the surface is cut at z0 (its middle by default): the disk of the sphere's equator.
    const double disk = filledVolume(*shape<2>("type stl; file \"sphere.stl\";", dir), dx);
    EXPECT_NEAR(disk, M_PI * 0.04, 0.05 * 2 * M_PI * 0.2 * dx + 0.01 * M_PI * 0.04);
    fs::remove_all(dir);
}

TEST(Shapes, stlTransformScalesRotatesAndTranslates)
{
    const fs::path dir = sphdem::test::scratchDirectory("stlTransform");
    writeCube(dir / "constant" / "triSurface" / "mm.stl", 200);  // a 200 mm cube
    const auto s = shape<3>("type stl; file \"mm.stl\"; scale 0.001; rotate { axis (0 0 1); angle 90; } translate (1 0 0);", dir);
    // Rotated by 90 degrees about z the cube spans x in [-0.2, 0] before the shift to [0.8, 1].
    EXPECT_LT(s->signedDistance(Vector3(0.9, 0.1, 0.1)), 0);
    EXPECT_GT(s->signedDistance(Vector3(1.1, 0.1, 0.1)), 0);
    EXPECT_NEAR(s->bounds().min.x(), 0.8, 1e-7);  // STL stores single-precision coordinates
    EXPECT_NEAR(filledVolume(*s, 0.01), 0.008, 1e-15);
    fs::remove_all(dir);
}

TEST(Shapes, brokenStlFilesAreRefused)
{
    const fs::path dir = sphdem::test::scratchDirectory("stlBroken");
    writeCube(dir / "constant" / "triSurface" / "open.stl", 1, true);
    writeCube(dir / "constant" / "triSurface" / "flipped.stl", 1, false, true);
    std::string e = errorOf([&] { shape<3>("type stl; file \"open.stl\";", dir); });
    EXPECT_NE(e.find("open.stl: the surface is not closed: 4 open edges"), std::string::npos) << e;
    e = errorOf([&] { shape<3>("type stl; file \"flipped.stl\";", dir); });
    EXPECT_NE(e.find("flipped.stl: inconsistent normals"), std::string::npos) << e;
    e = errorOf([&] { shape<3>("type stl; file \"absent.stl\";", dir); });
    EXPECT_NE(e.find("createParticlesDict:1: entry 'file': "), std::string::npos) << e;
    EXPECT_NE(e.find("absent.stl not found"), std::string::npos) << e;
    // A binary file whose header announces more triangles than it holds (VTK allocated them all:
    // 6 GB for the file the fuzzer found).
    {
        std::ofstream out(dir / "constant" / "triSurface" / "short.stl", std::ios::binary);
        const std::string header(80, '\0');
        const std::uint32_t count = 100000000;
        out.write(header.data(), 80);
        out.write(reinterpret_cast<const char*>(&count), 4);
        out << std::string(100, '\0');
    }
    e = errorOf([&] { shape<3>("type stl; file \"short.stl\";", dir); });
    EXPECT_NE(e.find("short.stl: a binary STL announcing 100000000 triangles needs 5000000084 bytes but the file has 184"),
              std::string::npos) << e;
    // Exactly 5% non-text bytes: VTK reads it as binary, so the check must too.
    {
        std::ofstream out(dir / "constant" / "triSurface" / "edge.stl", std::ios::binary);
        out << std::string(80, 'a') << std::string("\xff\xff\xff\x0f", 4) << std::string(15, 'a') << '\0';
    }
    e = errorOf([&] { shape<3>("type stl; file \"edge.stl\";", dir); });
    EXPECT_NE(e.find("a binary STL announcing 268435455 triangles"), std::string::npos) << e;
    std::ofstream(dir / "constant" / "triSurface" / "junk.stl") << "this is not an STL file\n";
    e = errorOf([&] { shape<3>("type stl; file \"junk.stl\";", dir); });
    EXPECT_NE(e.find("junk.stl: holds no triangles"), std::string::npos) << e;
    fs::remove_all(dir);
}
