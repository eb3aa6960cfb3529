// setPorosity's regions and the resistance closures: membership of each region type, overlapping
// regions (the later wins), the transition width, refusal of bad values with the entry named;
// closure coefficients against their formulas; unknown closures listed.

#include "PorousMedium.H"
#include "field/PorosityField.H"
#include "field/PorosityRegions.H"
#include "testHelpers.H"

#include <gtest/gtest.h>

#include <fstream>

using namespace sphdem;
using namespace sphdem::test;

namespace
{
PorosityRegions<2> regions2(const std::string& body, const std::filesystem::path& dir = std::filesystem::temp_directory_path())
{
    return PorosityRegions<2>(Dictionary::parse(body, "system/setPorosityDict"), dir);
}
}  // namespace

TEST(PorosityInput, RegionTypesOverlapAndTransition)
{
    const auto r = regions2("defaultPorosity 1; regions {"
                            " dam  { geometry { type box; min (0 0); max (1 1); } porosity 0.4; d50 0.01; }"
                            " core { geometry { type disk; centre (0.5 0.5); radius 0.2; } porosity 0.3; d50 0.02; }"
                            " band { geometry { type cylinder; point1 (2 0); point2 (2 1); radius 0.1; } porosity 0.5; d50 0.005; }"
                            " soft { geometry { type box; min (3 0); max (4 1); } porosity 0.6; d50 0.01; transitionWidth 0.2; } }");
    double e, d;
    r.at(Vector2(0.1, 0.1), e, d);
    EXPECT_EQ(e, 0.4);
    EXPECT_EQ(d, 0.01);
    r.at(Vector2(0.5, 0.55), e, d);
    EXPECT_EQ(e, 0.3) << "the later region wins where they overlap";
    EXPECT_EQ(d, 0.02);
    r.at(Vector2(2.05, 0.5), e, d);
    EXPECT_EQ(e, 0.5);
    r.at(Vector2(1.5, 0.5), e, d);
    EXPECT_EQ(e, 1.0) << "outside every region: the default";
    // Transition: linear over 0.2 m centred on the face x = 3.
    r.at(Vector2(3.0, 0.5), e, d);
    EXPECT_NEAR(e, 0.8, 1e-12) << "half way on the surface";
    r.at(Vector2(2.95, 0.5), e, d);
    EXPECT_NEAR(e, 1 - 0.25 * 0.4, 1e-12);
    r.at(Vector2(3.1, 0.5), e, d);
    EXPECT_NEAR(e, 0.6, 1e-12) << "full value from w/2 inside";
    r.at(Vector2(2.9, 0.5), e, d);
    EXPECT_EQ(e, 1.0) << "no change from w/2 outside";
}

TEST(PorosityInput, ClosedStlRegion)
{
    const auto dir = scratchDirectory("porosityStl");
    std::filesystem::create_directories(dir / "constant" / "triSurface");
    std::ofstream os(dir / "constant" / "triSurface" / "cube.stl");
    // Unit cube [0,1]^3, 12 outward triangles.
    const double v[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    const int t[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4}, {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
    os << "solid cube\n";
    for (const auto& f : t)
    {
        os << "facet normal 0 0 0\nouter loop\n";
        for (int k : f) os << "vertex " << v[k][0] << ' ' << v[k][1] << ' ' << v[k][2] << '\n';
        os << "endloop\nendfacet\n";
    }
    os << "endsolid cube\n";
    os.close();
    const PorosityRegions<3> r(Dictionary::parse("regions { mound { geometry { type stl; file cube.stl; } porosity 0.45; d50 0.03; } }",
                                                 "system/setPorosityDict"), dir);
    double e, d;
    r.at(Vector3(0.5, 0.5, 0.5), e, d);
    EXPECT_EQ(e, 0.45);
    r.at(Vector3(1.5, 0.5, 0.5), e, d);
    EXPECT_EQ(e, 1.0);
    std::filesystem::remove_all(dir);
}

TEST(PorosityInput, BadValuesAreRefusedWithTheEntry)
{
    const auto error = [](const std::string& body) { return errorOf([&] { regions2(body); }); };
    std::string m = error("regions { dam { geometry { type box; min (0 0); max (1 1); } porosity 1.2; d50 0.01; } }");
    EXPECT_NE(m.find("regions.dam.porosity"), std::string::npos) << m;
    EXPECT_NE(m.find("(0, 1]"), std::string::npos) << m;
    m = error("regions { dam { geometry { type box; min (0 0); max (1 1); } porosity 0; d50 0.01; } }");
    EXPECT_NE(m.find("(0, 1]"), std::string::npos) << m;
    m = error("regions { dam { geometry { type box; min (0 0); max (1 1); } porosity 0.4; d50 -1; } }");
    EXPECT_NE(m.find("regions.dam.d50"), std::string::npos) << m;
    EXPECT_NE(m.find("d50 > 0"), std::string::npos) << m;
    m = error("defaultPorosity 0.5; regions { }");
    EXPECT_NE(m.find("defaultD50"), std::string::npos) << m << " (a porous default needs a grain size)";
    m = error("regions { dam { porosity 0.4; d50 0.01; } }");
    EXPECT_NE(m.find("geometry"), std::string::npos) << m;
    m = errorOf([] { ResistanceModel::New(Dictionary::parse("resistanceModel Darcy;", "constant/porosityProperties")); });
    EXPECT_NE(m.find("Unknown resistanceModel type 'Darcy'"), std::string::npos) << m;
    EXPECT_NE(m.find("(Engelund Ergun Jensen2014 none vanGent)"), std::string::npos) << m;
}

// Closure coefficients against their formulas at eps 0.4, d 10 mm, nu 1e-6 (exact up to
// round-off), and zero in clear water.
TEST(PorosityInput, ClosureCoefficients)
{
    const double e = 0.4, d = 0.01, nu = 1e-6, s = 1 - e, e3 = e * e * e;
    struct Expect { std::string text; double a, b; };
    const Expect cases[] = {
        {"resistanceModel Ergun;", 150 * s * s / e3 * nu / (d * d), 1.75 * s / e3 / d},
        {"resistanceModel vanGent;", 1000 * s * s / e3 * nu / (d * d), 1.1 * s / e3 / d},
        {"resistanceModel vanGent; vanGentCoeffs { KC 10; }", 1000 * s * s / e3 * nu / (d * d), 1.1 * 1.75 * s / e3 / d},
        {"resistanceModel Engelund;", 780 * s * s * s / (e * e) * nu / (d * d), 1.8 * s / e3 / d},
        {"resistanceModel Jensen2014; Jensen2014Coeffs { alpha 600; }", 600 * s * s / e3 * nu / (d * d), 2.0 * s / e3 / d},
        {"resistanceModel none;", 0, 0}};
    for (const Expect& c : cases)
    {
        const auto model = ResistanceModel::New(Dictionary::parse(c.text, "constant/porosityProperties"));
        const ResistanceCoefficients k = model->coefficients(e, d, nu);
        EXPECT_NEAR(k.a, c.a, 1e-12 * (c.a + 1)) << c.text;
        EXPECT_NEAR(k.b, c.b, 1e-12 * (c.b + 1)) << c.text;
        const ResistanceCoefficients clear = model->coefficients(1.0, d, nu);
        EXPECT_EQ(clear.a, 0.0);
        EXPECT_EQ(clear.b, 0.0);
    }
}

// The sampled field: porosity interpolates linearly (a constant field stays exactly constant),
// the grain size is averaged over the solid, so next to clear water it keeps the medium's value
// instead of falling towards zero (where the resistance ~ 1/d^2 would explode).
TEST(PorosityInput, FieldInterpolation)
{
    PorosityField<2> f;
    f.origin = Vector2(0, 0);
    f.spacing = 1;
    f.points = {2, 2};
    f.porosity = {1.0, 0.4, 1.0, 0.4};  // clear at x = 0, porous at x = 1
    f.d50 = {0.0, 0.01, 0.0, 0.01};
    double e, d;
    f.at(Vector2(0.5, 0.5), e, d);
    EXPECT_NEAR(e, 0.7, 1e-15);
    EXPECT_NEAR(d, 0.01, 1e-15);
    f.at(Vector2(5, 0.5), e, d);
    EXPECT_EQ(e, f.defaultPorosity) << "outside the grid: the default";
    f.porosity.assign(4, 1.0);
    f.at(Vector2(0.3, 0.7), e, d);
    EXPECT_EQ(e, 1.0) << "exactly clear";
}

// Every closure adds itself to the table from its own file: the table is what an unknown name is
// answered with, and each name in it builds the closure of that name.
TEST(PorosityInput, closuresAreTheRegisteredTable)
{
    EXPECT_EQ(ResistanceModel::Table::names(), (std::vector<std::string>{"Engelund", "Ergun", "Jensen2014", "none", "vanGent"}));
    EXPECT_EQ(ResistanceModel::names(), ResistanceModel::Table::names());
    for (const std::string& name : ResistanceModel::Table::names())
        EXPECT_EQ(ResistanceModel::New(Dictionary::parse("resistanceModel " + name + ";", "p"))->name(), name);
    const std::string m = errorOf([] { ResistanceModel::New(Dictionary::parse("resistanceModel ergun;", "p")); });
    EXPECT_NE(m.find("(did you mean 'Ergun'?). Valid resistanceModel types are: " + listNames(ResistanceModel::Table::names())),
              std::string::npos) << m;
}
