// Walls: a grain rolling over a triangulated plane (STL) follows the same path as on the
// analytic plane, also across triangle edges and vertices; contacts with a mesh are counted
// once per feature (face before edge before vertex); moving walls push grains; boxes.

#include "DemTestCase.H"

#include <gtest/gtest.h>

#include <fstream>

using namespace sphdem;
using namespace sphdem::test;

namespace
{

const double d = 2.7e-3, g = 9.81;

// An ascii STL of the rectangle spanned by corner + s a + t b (s, t in [0, 1]) in nA x nB cells.
void writePlaneStl(const std::filesystem::path& file, const Vector3& corner, const Vector3& a, const Vector3& b,
                   int nA, int nB)
{
    std::filesystem::create_directories(file.parent_path());
    std::ofstream os(file);
    os.precision(17);
    os << "solid plane\n";
    const Vector3 n = a.cross(b).normalized();
    const auto p = [&](int i, int j) { return Vector3(corner + a * (double(i) / nA) + b * (double(j) / nB)); };
    const auto facet = [&](const Vector3& x, const Vector3& y, const Vector3& z)
    {
        os << " facet normal " << n.transpose() << "\n  outer loop\n";
        for (const Vector3* v : {&x, &y, &z}) os << "   vertex " << v->transpose() << '\n';
        os << "  endloop\n endfacet\n";
    };
    for (int i = 0; i < nA; ++i)
        for (int j = 0; j < nB; ++j)
        {
            facet(p(i, j), p(i + 1, j), p(i + 1, j + 1));
            facet(p(i, j), p(i + 1, j + 1), p(i, j + 1));
        }
    os << "endsolid plane\n";
}

const std::string contacts = "contactModel { normal linear; tangential linear; rolling constantTorque; }\n"
                             "grainGrain { stiffness 1e4; restitution 0.5; friction 0.3; rollingFriction 0.05; }\n"
                             "grainWall  { stiffness 1e4; restitution 0.5; friction 0.3; rollingFriction 0.05; }\n";

}  // namespace

// 3D: launched sliding diagonally (so it crosses edges and passes near vertices) with spin
// about another axis, over 0.25 s (sliding, then rolling with resistance). Face contacts give the
// plane's normal and overlap to round-off and the spring moves from triangle to triangle, so
// the paths agree to 1e-9 m over 0.1 m travelled (a lost or doubled edge contact, or a reset
// spring, shows as a jump of 1e-5 m or more).
TEST(DemWalls, TriangulatedPlaneEqualsAnalyticPlane3D)
{
    const auto dir = scratchDirectory("stlPlane3D");
    writePlaneStl(dir / "constant" / "triSurface" / "floor.stl", Vector3(-0.02, -0.02, 0), Vector3(0.2, 0, 0),
                  Vector3(0, 0.2, 0), 23, 17);
    std::array<Vector3, 2> x, u, w;
    for (int k = 0; k < 2; ++k)
    {
        DemTestCase<3> c;
        c.add(vec(0, 0, d / 2 + 1e-5), d, vec(0.4, 0.25, -0.05));
        c.grains.addField<Vector3>("omega")[0] = Vector3(30, -20, 50);
        DemSolver<3>& s = c.start(contacts + (k == 0 ? "walls { floor { type plane; point (0 0 0); normal (0 0 1); } }\n"
                                                     : "walls { floor { type triSurfaceMesh; file floor.stl; } }\n"),
                                  vec(0, 0, -g), dir);
        s.advance(0.25);
        x[k] = c.x(0), u[k] = c.u(0), w[k] = c.omega(0);
    }
    EXPECT_GT((x[0] - Vector3(0, 0, d / 2)).norm(), 0.05) << "the grain should travel across many triangles";
    EXPECT_LT((x[1] - x[0]).norm(), 1e-9);
    EXPECT_LT((u[1] - u[0]).norm(), 1e-8);
    EXPECT_LT((w[1] - w[0]).norm() * d / 2, 1e-8);
    std::filesystem::remove_all(dir);
}

// 2D: the surface y = 0 spanning z in [-0.1, 0.1] is cut by z = 0 into segments; a slab sphere
// rolls over their joints as over the analytic line.
TEST(DemWalls, TriangulatedPlaneEqualsAnalyticPlane2D)
{
    const auto dir = scratchDirectory("stlPlane2D");
    writePlaneStl(dir / "constant" / "triSurface" / "floor.stl", Vector3(-0.02, 0, -0.1), Vector3(0, 0, 0.2),
                  Vector3(0.2, 0, 0), 3, 29);
    std::array<Vector2, 2> x, u;
    std::array<double, 2> w;
    for (int k = 0; k < 2; ++k)
    {
        DemTestCase<2> c;
        c.add(vec(0, d / 2 + 1e-5), d, vec(0.5, -0.05));
        c.grains.addField<scalar>("omega")[0] = 40;
        DemSolver<2>& s = c.start(contacts + (k == 0 ? "walls { floor { type plane; point (0 0); normal (0 1); } }\n"
                                                     : "walls { floor { type triSurfaceMesh; file floor.stl; } }\n"),
                                  vec(0, -g), dir);
        s.advance(0.25);
        x[k] = c.x(0), u[k] = c.u(0), w[k] = c.omega(0);
    }
    EXPECT_GT(x[0].x(), 0.05);
    EXPECT_LT((x[1] - x[0]).norm(), 1e-9);
    EXPECT_LT((u[1] - u[0]).norm(), 1e-8);
    EXPECT_LT(std::abs(w[1] - w[0]) * d / 2, 1e-8);
    std::filesystem::remove_all(dir);
}

// One contact per touched feature: a grain resting over a shared edge or a shared vertex of a
// flat mesh touches once; on a ridge (two faces meeting at 120 degrees) it touches the edge
// once, with the normal of the ridge's bisector.
TEST(DemWalls, MeshContactsCountEachFeatureOnce)
{
    const auto dir = scratchDirectory("meshFeatures");
    writePlaneStl(dir / "constant" / "triSurface" / "flat.stl", Vector3(0, 0, 0), Vector3(0.01, 0, 0), Vector3(0, 0.01, 0), 2, 2);
    // Ridge along y at x = 0.005: two faces sloping down at 30 degrees either side.
    {
        std::ofstream os(dir / "constant" / "triSurface" / "ridge.stl");
        const double h = 0.005 * std::tan(M_PI / 6);
        os << "solid ridge\n";
        const auto facet = [&](const Vector3& a, const Vector3& b, const Vector3& c)
        {
            os << " facet normal 0 0 1\n  outer loop\n";
            for (const Vector3* v : {&a, &b, &c}) os << "   vertex " << v->transpose() << '\n';
            os << "  endloop\n endfacet\n";
        };
        const Vector3 a(0, 0, 0), b(0.005, 0, h), c(0.005, 0.01, h), e(0, 0.01, 0), f(0.01, 0, 0), k(0.01, 0.01, 0);
        facet(a, b, c), facet(a, c, e), facet(b, f, k), facet(b, k, c);
        os << "endsolid ridge\n";
        // The same turned upside down: a valley.
        std::ofstream v(dir / "constant" / "triSurface" / "valley.stl");
        v << "solid valley\n";
        const Vector3 B(0.005, 0, -h), C(0.005, 0.01, -h);
        for (const auto& t : {std::array<Vector3, 3>{a, B, C}, {a, C, e}, {B, f, k}, {B, k, C}})
        {
            v << " facet normal 0 0 1\n  outer loop\n";
            for (const Vector3& p : t) v << "   vertex " << p.transpose() << '\n';
            v << "  endloop\n endfacet\n";
        }
        v << "endsolid valley\n";
    }
    const auto countAt = [&](const std::string& file, const Vector3& x)
    {
        DemTestCase<3> c;
        c.add(x, d);
        DemSolver<3>& s = c.start(contacts + "walls { w { type triSurfaceMesh; file " + file + "; } }\n", vec(0, 0, 0), dir);
        return s.nWallContacts();
    };
    const double z = d / 2 - 1e-5;
    EXPECT_EQ(countAt("flat.stl", vec(0.0025, 0.0025, z)), 1u) << "inside a face";
    EXPECT_EQ(countAt("flat.stl", vec(0.005, 0.0025, z)), 1u) << "over an edge shared by two triangles";
    EXPECT_EQ(countAt("flat.stl", vec(0.005, 0.005, z)), 1u) << "over a vertex shared by six triangles";
    EXPECT_EQ(countAt("flat.stl", vec(0.004, 0.005, z)), 1u) << "near an edge and a vertex";
    const double h = 0.005 * std::tan(M_PI / 6);
    EXPECT_EQ(countAt("ridge.stl", vec(0.005, 0.005, h + z)), 1u) << "on the ridge";
    // Centre above the valley floor at the height where it touches both faces (distance H cos 30).
    const double H = (d / 2 - 1e-5) / std::cos(M_PI / 6);
    EXPECT_EQ(countAt("valley.stl", vec(0.005, 0.005, -h + H)), 2u) << "in the valley: both faces";
    std::filesystem::remove_all(dir);
}

// A plane moving at 0.1 m/s into a grain at rest (no gravity, e = 1) sends it off at 0.2 m/s
// (elastic reflection in the wall's frame), within 1% as the restitution tests.
TEST(DemWalls, MovingWallReflectsGrainInItsFrame)
{
    DemTestCase<3> c;
    c.add(vec(0.0, 0, d / 2 + 1e-4), d);
    DemSolver<3>& s = c.start("contactModel { tangential none; }\ngrainWall { stiffness 1e4; restitution 1; }\n"
                              "grainGrain { stiffness 1e4; restitution 1; }\n"
                              "walls { piston { type plane; point (0 0 0); normal (0 0 1); motion { velocity (0 0 0.1); "
                              "startTime 0; endTime 0.01; } } }\n");
    s.advance(0.01);
    EXPECT_NEAR(c.u(0).z(), 0.2, 0.002);
    EXPECT_NEAR(s.walls()[0]->displacement(0.02).z(), 0.001, 1e-12) << "the wall stops at endTime";
}

// A grain in a box container: touches the floor and a side wall at once (two contacts); a
// solid box as an obstacle: a grain on its edge touches once, from the edge's direction.
TEST(DemWalls, BoxInsideAndOutside)
{
    DemTestCase<3> c;
    c.add(vec(d / 2 - 1e-5, 0.005, d / 2 - 1e-5), d);
    DemSolver<3>& s = c.start(contacts + "walls { tank { type box; min (0 0 0); max (0.01 0.01 0.01); side inside; } }\n");
    EXPECT_EQ(s.nWallContacts(), 2u);
    DemTestCase<3> o;
    const double r = d / 2 - 1e-5;
    o.add(vec(-r / std::sqrt(2.0), 0.005, 0.01 + r / std::sqrt(2.0)), d);
    DemSolver<3>& t = o.start(contacts + "walls { block { type box; min (0 0 0); max (0.01 0.01 0.01); side outside; } }\n");
    EXPECT_EQ(t.nWallContacts(), 1u);
    EXPECT_LT(o.grains.field<Vector3>("force")[0].normalized().dot(Vector3(-1, 0, 1).normalized()) - 1, 1e-12);
}

// The grains' load on a wall (what the forces function object reports): two grains resting on
// the floor, settled for 0.5 s (restitution 0.5: at rest within 1e-6 of their weight), press on
// it with their weight, in 2D per unit depth (a grain a sphere in a slab d thick: m g / d); the
// side wall they do not touch carries nothing; an unknown wall is refused, listing the walls.
TEST(DemWalls, WallLoadIsTheRestingGrainsWeight)
{
    for (int dim : {2, 3})
    {
        const std::string walls = dim == 2 ? "walls { floor { type plane; point (0 0); normal (0 1); } side { type plane; point (0.1 0); normal (-1 0); } }"
                                           : "walls { floor { type plane; point (0 0 0); normal (0 1 0); } side { type plane; point (0.1 0 0); normal (-1 0 0); } }";
        double load = 0, side = 0, weight = 0;
        if (dim == 2)
        {
            DemTestCase<2> c;
            c.add(Vector2(0.02, d / 2), d), c.add(Vector2(0.05, d / 2), d);
            auto& dem = c.start(contacts + "shape2D sphere;\n" + walls, Vector2(0, -g));
            for (int k = 0; k < 500; ++k) dem.advance(1e-3);
            load = -dem.wallLoad("floor").y(), side = dem.wallLoad("side").norm();
            weight = 2 * 2500 * M_PI / 6 * d * d * d * g / d;
            EXPECT_NE(errorOf([&] { dem.wallLoad("lid"); }).find("(floor side)"), std::string::npos);
        }
        else
        {
            DemTestCase<3> c;
            c.add(Vector3(0.02, d / 2, 0.01), d), c.add(Vector3(0.05, d / 2, 0.01), d);
            auto& dem = c.start(contacts + walls, Vector3(0, -g, 0));
            for (int k = 0; k < 500; ++k) dem.advance(1e-3);
            load = -dem.wallLoad("floor").y(), side = dem.wallLoad("side").norm();
            weight = 2 * 2500 * M_PI / 6 * d * d * d * g;
        }
        EXPECT_NEAR(load / weight, 1, 1e-6) << dim << "D";
        EXPECT_EQ(side, 0) << dim << "D";
    }
}
