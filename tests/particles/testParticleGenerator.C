// createParticlesDict regions: wall layers give full kernel support next to flat, staircase and
// sloping walls; wall normals and distances describe the true surface; grain packs have the
// requested count and no overlap; later regions carve earlier ones; bad input is refused.

#include "generation/ParticleGenerator.H"
#include "kernels/Kernels.H"
#include "kernels/LatticeSums.H"
#include "neighbours/PairList.H"
#include "testHelpers.H"

#include <gtest/gtest.h>

using namespace sphdem;
using sphdem::test::errorOf;

namespace
{

const double dx = 0.01;
const double hRatio = 1.3;  // h / dx; Wendland C2 support 2h = 2.6 dx -> 3 wall layers

template<int Dim>
ParticleGenerator<Dim> generate(const std::string& regions, const Vector<Dim>& g = Vector<Dim>::Zero())
{
    static Dictionary dict;  // the generator keeps a reference
    dict = Dictionary::parse("spacing 0.01;\nregions\n{\n" + regions + "\n}\n", "createParticlesDict");
    ParticleGenerator<Dim> gen(dict, ".", g, 2 * hRatio);
    gen.generate();
    return gen;
}

template<int Dim>
const ParticleSet<Dim>& setNamed(ParticleGenerator<Dim>& gen, const std::string& name)
{
    for (const auto& s : gen.sets())
        if (s.name() == name) return s;
    throw FatalError("no set " + name);
}

// Shepard sum sum_j V_j W_ij over fluid and wall particles for every fluid particle, divided by
// the same sum in the bulk (a full lattice): 1 where the support is complete.
template<int Dim>
std::vector<double> relativeShepard(const ParticleSet<Dim>& fluid, const ParticleSet<Dim>& wall)
{
    std::vector<Vector<Dim>> all = fluid.position();
    all.insert(all.end(), wall.position().begin(), wall.position().end());
    const WendlandC2<Dim> kernel(hRatio * dx);
    const double radius = 2 * hRatio * dx;
    Domain<Dim> domain;
    domain.lower = domain.upper = all[0];
    for (const auto& x : all) domain.lower = domain.lower.cwiseMin(x), domain.upper = domain.upper.cwiseMax(x);
    domain.upper.array() += 1e-9;
    CellList<Dim> cells;
    cells.build(all, radius, domain);
    PairList pairs;
    buildPairList(fluid.position(), all, cells, radius, false, pairs);
    // The bulk value: the same sum over an unbounded lattice.
    double bulk = 0;
    forEachLatticeOffset<Dim>(dx, radius, [&](const Vector<Dim>& r) { bulk += std::pow(dx, Dim) * kernel.W(r.norm()); });
    std::vector<double> ratio(fluid.size());
    for (std::size_t i = 0; i < fluid.size(); ++i)
    {
        double sum = 0;
        for (std::size_t p = pairs.begin(i); p < pairs.end(i); ++p)
            sum += std::pow(dx, Dim) * kernel.W((fluid.position()[i] - all[pairs.neighbours[p]]).norm());
        ratio[i] = sum / bulk;
    }
    return ratio;
}

template<int Dim>
void expectFullSupport(ParticleGenerator<Dim>& gen)
{
    const auto ratio = relativeShepard(setNamed(gen, "water"), setNamed(gen, "walls"));
    // Complete support gives exactly the bulk sum; the issue's bar is 1%. A missing layer drops
    // the sum near walls by about 5%, so the test can fail.
    for (std::size_t i = 0; i < ratio.size(); ++i) ASSERT_NEAR(ratio[i], 1.0, 0.01) << "fluid particle " << i;
}

}  // namespace

TEST(ParticleGenerator, closedBoxTankGivesFullSupport2D)
{
    auto gen = generate<2>(R"d(
        water { kind fluid; density 1000; geometry { type box; min (0 0); max (0.3 0.2); } }
        walls { kind wall; geometry { type box; min (0 0); max (0.3 0.2); } } )d");
    expectFullSupport(gen);
    // 3 layers: ceil(2.6).
    const auto& walls = setNamed(gen, "walls");
    double maxDistance = 0;
    for (double d : walls.field<scalar>("wallDistance")) maxDistance = std::max(maxDistance, d);
    EXPECT_LT(maxDistance, 3 * std::sqrt(2.0) * dx);
    EXPECT_GT(maxDistance, 2.5 * dx);
}

TEST(ParticleGenerator, closedBoxTankGivesFullSupport3D)
{
    auto gen = generate<3>(R"d(
        water { kind fluid; density 1000; geometry { type box; min (0 0 0); max (0.1 0.08 0.06); } }
        walls { kind wall; geometry { type box; min (0 0 0); max (0.1 0.08 0.06); } } )d");
    expectFullSupport(gen);
}

TEST(ParticleGenerator, staircaseAndSlopingWallsGiveFullSupport)
{
    // A round basin (staircase wall on the lattice) and a 30-degree slope.
    auto round = generate<2>(R"d(
        water { kind fluid; density 1000; geometry { type disk; centre (0.2 0.2); radius 0.15; } }
        walls { kind wall; geometry { type disk; centre (0.2 0.2); radius 0.15; } } )d");
    expectFullSupport(round);
    const std::string slope = R"d(geometry { type intersection; shapes {
            b { type box; min (0 0); max (0.4 0.3); }
            s { type halfSpace; point (0 0.05); normal (0.5 -0.8660254037844386); } } })d";
    auto sloped = generate<2>("water { kind fluid; density 1000; " + slope + " }\n walls { kind wall; " + slope + " }");
    expectFullSupport(sloped);
    // On the slope face, the wall normal is the plane's inward normal and the distance is exact.
    const auto& walls = setNamed(sloped, "walls");
    const Vector2 n(-0.5, 0.8660254037844386), p(0, 0.05);
    int onSlope = 0;
    for (std::size_t i = 0; i < walls.size(); ++i)
    {
        const Vector2& x = walls.position()[i];
        if (x.x() < 0.1 || x.x() > 0.3 || x.y() < 0.0) continue;  // away from box corners
        const double d = -(x - p).dot(n);
        if (d <= 0) continue;
        ++onSlope;
        EXPECT_NEAR((walls.field<Vector2>("wallNormal")[i] - n).norm(), 0, 1e-6) << i;
        EXPECT_NEAR(walls.field<scalar>("wallDistance")[i], d, 1e-9) << i;
    }
    EXPECT_GT(onSlope, 30);
}

TEST(ParticleGenerator, openTopAndHydrostaticPressure)
{
    auto gen = generate<2>(R"d(
        water { kind fluid; density 1000; geometry { type box; min (0 0); max (0.1 0.1); } hydrostatic { freeSurface 0.1; } }
        walls { kind wall; open (yMax); geometry { type box; min (0 0); max (0.1 0.3); } } )d", Vector2(0, -9.81));
    const auto& water = setNamed(gen, "water");
    for (std::size_t i = 0; i < water.size(); ++i)
        EXPECT_NEAR(water.field<scalar>("p")[i], 1000 * 9.81 * (0.1 - water.position()[i].y()), 1e-9);
    for (const auto& x : setNamed(gen, "walls").position()) EXPECT_LT(x.y(), 0.3);
    EXPECT_NEAR(water.field<scalar>("mass")[0], 1000 * dx * dx, 1e-15);
}

// The water set records the spacing of a square lattice of its particles' volume: the one the
// solver's kernel sums assume (a hexagonal lattice of spacing s holds sqrt(3)/2 s^2 a particle).
// Water made on two lattices records none and leaves it to the solver.
TEST(ParticleGenerator, theWaterRecordsItsLatticeSpacing)
{
    auto square = generate<2>("water { kind fluid; density 1000; geometry { type box; min (0 0); max (0.1 0.1); } }");
    EXPECT_NEAR(setNamed(square, "water").spacing(), dx, 1e-17);
    auto hexagonal = generate<2>("water { kind fluid; lattice hexagonal; density 1000; geometry { type box; min (0 0); max (0.1 0.1); } }");
    EXPECT_NEAR(setNamed(hexagonal, "water").spacing(), dx * std::sqrt(std::sqrt(3.0) / 2), 1e-17);
    auto both = generate<2>(R"d(
        low  { kind fluid; set water; density 1000; geometry { type box; min (0 0); max (0.1 0.1); } }
        high { kind fluid; set water; lattice hexagonal; density 1000; geometry { type box; min (0 0.1); max (0.1 0.2); } } )d");
    EXPECT_EQ(setNamed(both, "water").spacing(), 0.0);
}

TEST(ParticleGenerator, laterRegionsCarveEarlierOnes)
{
    // A gate (a solid wall block) carves the water; grains keep the water (it flows through them).
    auto gen = generate<2>(R"d(
        water { kind fluid; density 1000; geometry { type box; min (0 0); max (0.3 0.2); } }
        beads { kind grain; diameter 0.004; density 2500; geometry { type box; min (0 0); max (0.1 0.1); } }
        gate  { kind wall; set gateWall; side inside; geometry { type box; min (0.15 0); max (0.18 0.25); } } )d");
    const auto& water = setNamed(gen, "water");
    EXPECT_EQ(water.size(), 30u * 20u - 3u * 20u);
    for (const auto& x : water.position()) EXPECT_FALSE(x.x() > 0.15 && x.x() < 0.18) << x.transpose();
    EXPECT_EQ(gen.summary()[2].carved, 60u);
}

TEST(ParticleGenerator, hexagonalGrainPackWithExactCount)
{
    const Vector2 g(0, -9.81);
    auto gen = generate<2>(R"d(beads { kind grain; diameter 0.0027; density 2500; count 7920;
                          geometry { type box; min (0 0); max (0.3 0.3); } })d", g);
    const auto& beads = setNamed(gen, "beads");
    ASSERT_EQ(beads.size(), 7920u);
    // Close packed: neighbours exactly one diameter apart, none closer (round-off only).
    Domain<2> domain;
    domain.upper = Vector2(0.3, 0.3);
    CellList<2> cells;
    cells.build(beads.position(), 0.0027 * 1.01, domain);
    PairList pairs;
    buildPairList(beads.position(), beads.position(), cells, 0.0027 * 1.01, true, pairs);
    for (std::size_t i = 0; i < beads.size(); ++i)
        for (std::size_t p = pairs.begin(i); p < pairs.end(i); ++p)
            ASSERT_GE((beads.position()[i] - beads.position()[pairs.neighbours[p]]).norm(), 0.0027 * (1 - 1e-9));
    // Filled from the bottom up: the pack is as high as its rows need and no higher.
    double top = 0;
    for (const auto& x : beads.position()) top = std::max(top, x.y());
    const double perRow = std::floor(0.3 / 0.0027), rows = std::ceil(7920 / perRow);
    EXPECT_LT(top, rows * 0.0027 * std::sqrt(3.0) / 2 + 0.0027 / 2);
    EXPECT_NEAR(beads.field<scalar>("mass")[0], 2500 * M_PI / 6 * std::pow(0.0027, 3), 1e-18);
}

TEST(ParticleGenerator, hexagonalPitchLoosensTheFccPack)
{
    // FCC sites pitch d apart fill pi / (3 sqrt(2)) / pitch^3 of the volume: 0.7405 at 1, 0.6217 at
    // 1.06 (porosity 0.378, a poured bed's). Counted in a window of 3 x 3 x 3 whole cubic cells
    // (side a = sqrt(2) pitch d) shifted a quarter cell off the sites, which holds 4 per cell
    // exactly when the lattice has that cell: a wrong pitch or basis misses by a whole layer.
    for (const double pitch : {1.0, 1.06})
    {
        auto gen = generate<3>("beads { kind grain; diameter 0.002; density 2500; pitch " + std::to_string(pitch)
                               + "; geometry { type box; min (0 0 0); max (0.04 0.04 0.04); } }");
        const auto& beads = setNamed(gen, "beads");
        const double a = std::sqrt(2.0) * pitch * 0.002, lo = 0.001 + 0.75 * a, hi = lo + 3 * a;
        long inside = 0;
        for (const auto& x : beads.position()) inside += (x.array() >= lo).all() && (x.array() < hi).all() ? 1 : 0;
        const double solid = double(inside) * M_PI / 6 * std::pow(0.002, 3) / std::pow(hi - lo, 3);
        EXPECT_NEAR(solid, M_PI / (3 * std::sqrt(2.0)) / std::pow(pitch, 3), 1e-9) << "pitch " << pitch;
        // Nearest sites exactly pitch d apart (none closer).
        double nearest = 1;
        for (std::size_t i = 1; i < beads.size(); ++i) nearest = std::min(nearest, (beads.position()[i] - beads.position()[0]).norm());
        EXPECT_NEAR(nearest, pitch * 0.002, 1e-12);
    }
    const std::string e = errorOf([] {
        generate<3>("beads { kind grain; diameter 0.002; density 2500; pitch 0.9; geometry { type box; min (0 0 0); max (0.01 0.01 0.01); } }");
    });
    EXPECT_NE(e.find("pitch"), std::string::npos) << e;
}

TEST(ParticleGenerator, randomPolydispersePacksHaveNoOverlap)
{
    for (const char* dist : {"type uniform; min 0.002; max 0.004;", "type normal; mean 0.003; standardDeviation 0.0004;",
                             "type logNormal; median 0.003; sigma 0.15;"})
    {
        auto gen = generate<3>(std::string(R"d(beads { kind grain; density 2500; packing random; count 400; seed 3;
                 distribution { )d") + dist + "} geometry { type box; min (0 0 0); max (0.05 0.05 0.05); } }");
        const auto& beads = setNamed(gen, "beads");
        ASSERT_EQ(beads.size(), 400u) << dist;
        const auto& d = beads.field<scalar>("d");
        for (std::size_t i = 0; i < beads.size(); ++i)
        {
            for (int k = 0; k < 3; ++k)
            {
                EXPECT_GE(beads.position()[i][k], 0.5 * d[i] - 1e-15);
                EXPECT_LE(beads.position()[i][k], 0.05 - 0.5 * d[i] + 1e-15);
            }
            for (std::size_t j = 0; j < i; ++j)
                ASSERT_GE((beads.position()[i] - beads.position()[j]).norm(), 0.5 * (d[i] + d[j]) * (1 - 1e-12)) << dist;
        }
    }
}

TEST(ParticleGenerator, grainRegionsStartMovingAndSpinning)
{
    auto gen2 = generate<2>(R"d(beads { kind grain; diameter 0.01; density 2500; velocity (1.5 -2); angularVelocity 30;
                           geometry { type box; min (0 0); max (0.05 0.05); } })d");
    const auto& b2 = setNamed(gen2, "beads");
    ASSERT_GT(b2.size(), 0u);
    for (std::size_t i = 0; i < b2.size(); ++i)
    {
        EXPECT_EQ(b2.field<Vector2>("U")[i], Vector2(1.5, -2));
        EXPECT_EQ(b2.field<scalar>("omega")[i], 30.0);  // 2D: about z, the DEM's scalar spin
    }
    auto gen3 = generate<3>(R"d(beads { kind grain; diameter 0.01; density 2500; angularVelocity (0 0 -4);
                           geometry { type box; min (0 0 0); max (0.03 0.03 0.03); } })d");
    const auto& b3 = setNamed(gen3, "beads");
    ASSERT_GT(b3.size(), 0u);
    EXPECT_EQ(b3.field<Vector3>("omega")[0], Vector3(0, 0, -4));
    EXPECT_EQ(b3.field<Vector3>("U")[0], Vector3::Zero());
}

TEST(ParticleGenerator, theVolumeMadeIsSetAgainstTheRegions)
{
    // 0.2945 x 0.3533 m at 10 mm: 29 x 35 particles hold 0.1015 m^2 of the box's 0.10405 (-2.4%).
    testing::internal::CaptureStderr();
    auto gen = generate<2>("water { kind fluid; density 1000; geometry { type box; min (0 0); max (0.2945 0.3533); } }");
    const std::string warned = testing::internal::GetCapturedStderr();
    EXPECT_EQ(setNamed(gen, "water").size(), 29u * 35u);
    const std::string detail = gen.summary().at(0).detail;
    EXPECT_NE(detail.find("volume 0.1015 of the region's 0.1040"), std::string::npos) << detail;
    EXPECT_NE(detail.find("(-2.4%)"), std::string::npos) << detail;
    EXPECT_NE(warned.find("region 'water': its lattice holds a volume of 0.1015"), std::string::npos) << warned;
    // Faces on the lattice's planes: the volume asked for, exactly, and no warning.
    testing::internal::CaptureStderr();
    auto exact = generate<2>("water { kind fluid; density 1000; geometry { type box; min (0 0); max (0.3 0.35); } }");
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    EXPECT_NE(exact.summary().at(0).detail.find("(+0.0%)"), std::string::npos) << exact.summary().at(0).detail;
}

TEST(ParticleGenerator, badRegionsAreRefused)
{
    const auto error = [](const std::string& regions) { return errorOf([&] { generate<2>(regions); }); };
    std::string e = error("a { kind liquid; geometry { type box; min (0 0); max (1 1); } }");
    EXPECT_NE(e.find("Unknown particle kind type 'liquid'. Valid particle kind types are: (fluid wall grain)"), std::string::npos) << e;
    e = error("a { kind grain; density 2500; diameter 0.5; count 10; geometry { type box; min (0 0); max (1 1); } }");
    EXPECT_NE(e.find("region 'a': the grain region holds 3 grains"), std::string::npos) << e;
    e = error("a { kind wall; open (top); geometry { type box; min (0 0); max (1 1); } }");
    EXPECT_NE(e.find("Unknown face type 'top'. Valid face types are: (xMin xMax yMin yMax)"), std::string::npos) << e;
    e = error("a { kind wall; open (yMax); geometry { type disk; centre (0 0); radius 1; } }");
    EXPECT_NE(e.find("open faces need a box geometry"), std::string::npos) << e;
    e = error("a { kind fluid; density 1000; geometry { type box; min (0 0); max (1 1); } }\n"
              "b { kind wall; set a; geometry { type box; min (0 0); max (1 1); } }");
    EXPECT_NE(e.find("set 'a' holds fluid particles"), std::string::npos) << e;
    e = error("a { kind fluid; density -1; geometry { type box; min (0 0); max (1 1); } }");
    EXPECT_NE(e.find("entry 'regions.a.density': expected a density > 0"), std::string::npos) << e;
    e = error("a { kind fluid; density 1000; carve (ghost); geometry { type box; min (0 0); max (1 1); } }");
    EXPECT_NE(e.find("Unknown set type 'ghost'"), std::string::npos) << e;
    // A misspelt optional entry would start the water at p = 0: refused, naming the one meant.
    e = error("a { kind fluid; density 1000; hydrostatc { freeSurface 1; } geometry { type box; min (0 0); max (1 1); } }");
    EXPECT_NE(e.find("entry 'regions.a.hydrostatc' is not a keyword here: did you mean 'hydrostatic'?"), std::string::npos) << e;
    // Two fluid regions over one place would put two particles at each point there.
    e = error("a { kind fluid; density 1000; geometry { type box; min (0 0); max (0.1 0.1); } }\n"
              "b { kind fluid; set a; density 1000; geometry { type box; min (0.05 0); max (0.2 0.1); } }");
    EXPECT_NE(e.find("createParticlesDict:5: the fluid regions 'a', 'b' of set 'a' overlap: 50 pair(s)"), std::string::npos) << e;
    e = errorOf([] {
        Dictionary d = Dictionary::parse("spacing -0.01; regions {}", "createParticlesDict");
        ParticleGenerator<2> g(d, ".", Vector2::Zero(), 2.6);
    });
    EXPECT_NE(e.find("entry 'spacing': expected a particle spacing > 0"), std::string::npos) << e;
}
