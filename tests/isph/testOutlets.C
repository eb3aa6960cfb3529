// Outlet zones (constant/openBoundaries): the water particles inside an outlet are removed and
// their mass counted exactly, the others keep their ids and fields; bad entries are refused
// naming the file and the entry.

#include "openBoundaries/Outlets.H"
#include "testHelpers.H"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace sphdem;
using namespace sphdem::test;

namespace
{
std::filesystem::path caseWith(const std::string& name, const std::string& openBoundaries)
{
    const auto dir = scratchDirectory(name);
    std::filesystem::create_directories(dir / "constant");
    std::ofstream(dir / "constant" / "openBoundaries") << "FoamFile { version 2.0; format ascii; class dictionary; object openBoundaries; }\n"
                                                       << openBoundaries;
    return dir;
}
}  // namespace

// 10 x 10 particles of 1e-3 kg at x, y = 0.5 .. 9.5 cm; the outlet x > 8 cm takes the last two
// columns: 20 particles, 0.02 kg; a second apply takes none; the kept particles are those with
// x < 8 cm, with their own ids and velocities.
TEST(Outlets, RemoveTheWaterInsideAndCountItsMass)
{
    ParticleSet<2> water("water", ParticleKind::fluid);
    auto& m = water.addField<scalar>("mass");
    auto& u = water.addField<Vector2>("U");
    water.append(100);
    for (std::size_t k = 0; k < 100; ++k)
    {
        water.position()[k] = Vector2((double(k % 10) + 0.5) * 0.01, (double(k / 10) + 0.5) * 0.01);
        m[k] = 1e-3;
        u[k] = Vector2(double(water.id()[k]), 0);
    }
    const auto dir = caseWith("outlets", "outlets { downstream { geometry { type box; min (0.08 -1); max (1 1); } } }\n");
    Outlets<2> outlets = Outlets<2>::read(dir);
    ASSERT_FALSE(outlets.empty());
    EXPECT_EQ(outlets.apply(water), 20u);
    EXPECT_EQ(water.size(), 80u);
    EXPECT_NEAR(outlets.massOut(), 0.02, 1e-15);
    EXPECT_EQ(outlets.apply(water), 0u);
    EXPECT_NEAR(outlets.massOut(), 0.02, 1e-15);
    for (std::size_t a = 0; a < water.size(); ++a)
    {
        EXPECT_LT(water.position()[a].x(), 0.08);
        EXPECT_EQ(water.field<Vector2>("U")[a].x(), double(water.id()[a])) << "fields travel with their particles";
    }
    std::ostringstream os;
    outlets.report(os);
    EXPECT_NE(os.str().find("downstream 0 particles"), std::string::npos) << os.str();
}

TEST(Outlets, NoFileNoOutlets)
{
    EXPECT_TRUE(Outlets<2>::read(scratchDirectory("noOutlets")).empty());
}

TEST(Outlets, BadEntriesAreRefused)
{
    const std::string noGeometry = errorOf([] { Outlets<2>::read(caseWith("outletsBad1", "outlets { out { box { min (0 0); max (1 1); } } }\n")); });
    EXPECT_NE(noGeometry.find("constant/openBoundaries"), std::string::npos) << noGeometry;
    EXPECT_NE(noGeometry.find("outlets.out"), std::string::npos) << noGeometry;
    EXPECT_NE(noGeometry.find("geometry"), std::string::npos) << noGeometry;
    const std::string badType = errorOf([] { Outlets<2>::read(caseWith("outletsBad2", "outlets { out { geometry { type boxx; } } }\n")); });
    EXPECT_NE(badType.find("did you mean 'box'"), std::string::npos) << badType;
}
