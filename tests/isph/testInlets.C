// Inlet buffers (constant/openBoundaries): the buffer is a lattice of the case's spacing filled
// to the level, its particles carry the inflow's velocity and hydrostatic pressure, the water
// that crosses the plane is counted in exactly, the buffer refills layer by layer, water that
// comes back is taken out; a level inlet moves with the water beside it; bad entries are refused
// naming the file and the entry.

#include "openBoundaries/Inlets.H"
#include "testHelpers.H"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace sphdem;
using namespace sphdem::test;

namespace
{
constexpr double dx = 0.01, R = 0.026, rho = 1000, g = 9.81;

std::filesystem::path caseWith(const std::string& name, const std::string& inlets)
{
    const auto dir = scratchDirectory(name);
    std::filesystem::create_directories(dir / "constant");
    std::ofstream(dir / "constant" / "openBoundaries") << "FoamFile { version 2.0; format ascii; class dictionary; object openBoundaries; }\n"
                                                       << "inlets { " << inlets << " }\n";
    return dir;
}

Inlets<2> read(const std::filesystem::path& dir)
{
    return Inlets<2>::read(dir, dx, R, rho, Vector2(0, -g));
}

ParticleSet<2> emptyWater()
{
    ParticleSet<2> water("water", ParticleKind::fluid);
    water.addField<scalar>("mass");
    water.addField<scalar>("p");
    water.addField<Vector2>("U");
    return water;
}

// What the solver does with imposed water: it moves with its given velocity.
void moveBuffers(ParticleSet<2>& water, const ImposedWater<2>& imposed, double dt)
{
    for (std::size_t a = 0; a < water.size(); ++a)
        if (imposed.imposed[a]) water.position()[a] += dt * imposed.velocity[a];
}

double bufferMass(const ParticleSet<2>& water)
{
    double m = 0;
    for (std::size_t a = 0; a < water.size(); ++a)
        if (water.field<label>("inlet")[a] > 0) m += water.field<scalar>("mass")[a];
    return m;
}

const std::string velocityInlet = "in { type velocity; buffer { min (-0.04 0); max (0 0.3); } direction (1 0); velocity 0.5; level 0.1; }";
// (R + dx = 0.036 m: the 0.04 m deep buffers are 4 layers; 0.02 m is too shallow.)
}  // namespace

// The buffer x in [-0.04, 0], filled below the level 0.1: 4 layers of 10 particles on the lattice
// (i + 1/2) dx, each with mass rho dx^2, velocity (0.5, 0) and pressure rho g (0.1 - y).
TEST(Inlets, FillTheBufferOnTheLattice)
{
    Inlets<2> inlets = read(caseWith("inletFill", velocityInlet));
    ASSERT_FALSE(inlets.empty());
    ParticleSet<2> water = emptyWater();
    inlets.feed(water);
    ASSERT_EQ(water.size(), 40u);
    const ImposedWater<2>& imposed = inlets.imposed();
    ASSERT_EQ(imposed.imposed.size(), 40u);
    for (std::size_t a = 0; a < water.size(); ++a)
    {
        const Vector2& x = water.position()[a];
        EXPECT_NEAR(std::fmod(x.x() + 1, dx), 0.5 * dx, 1e-12) << "on the lattice";
        EXPECT_NEAR(std::fmod(x.y(), dx), 0.5 * dx, 1e-12) << "on the lattice";
        EXPECT_GT(x.x(), -0.04);
        EXPECT_LT(x.y(), 0.1);
        EXPECT_TRUE(imposed.imposed[a]);
        EXPECT_EQ(imposed.velocity[a], Vector2(0.5, 0));
        EXPECT_NEAR(imposed.pressure[a], rho * g * (0.1 - x.y()), 1e-9);
        EXPECT_DOUBLE_EQ(water.field<scalar>("mass")[a], rho * dx * dx);
    }
    EXPECT_DOUBLE_EQ(inlets.massIn(), 0);
}

// Fed over 0.5 s at steps that do not divide the layer time dx/U = 0.02 s, the mass that crossed
// the plane is rho U H t up to the layer that is on its way (one layer: 1 kg of 25 kg); the
// buffer always holds 4 or 5 layers, and the water that left keeps its velocity as given.
TEST(Inlets, FeedRhoUHt)
{
    Inlets<2> inlets = read(caseWith("inletFeed", velocityInlet));
    ParticleSet<2> water = emptyWater();
    inlets.feed(water);
    const double dt = 0.0037, layer = 10 * rho * dx * dx;
    double t = 0;
    for (int step = 0; step < 135; ++step)
    {
        moveBuffers(water, inlets.imposed(), dt);
        t += dt;
        inlets.feed(water);
        ASSERT_GE(bufferMass(water), 4 * layer - 1e-12);
        ASSERT_LE(bufferMass(water), 5 * layer + 1e-12);
    }
    const double expected = rho * 0.5 * 0.1 * t;
    EXPECT_NEAR(inlets.massIn(), expected, layer) << "t = " << t;
    // Held = buffer + released: nothing appears or vanishes.
    double held = 0;
    for (double m : water.field<scalar>("mass")) held += m;
    EXPECT_NEAR(held, inlets.massIn() + bufferMass(water), 1e-9);
}

// Water the case was made with inside the buffer is replaced (not counted); water of the flow
// that later moves back into the buffer is taken out and counted against the inflow.
TEST(Inlets, WaterInsideTheBufferIsReplacedOrReturned)
{
    Inlets<2> inlets = read(caseWith("inletReturn", velocityInlet));
    ParticleSet<2> water = emptyWater();
    water.append(2);
    water.position()[0] = Vector2(-0.013, 0.05);  // inside the buffer: replaced
    water.position()[1] = Vector2(0.005, 0.05);   // in the flow
    for (std::size_t a = 0; a < 2; ++a) water.field<scalar>("mass")[a] = rho * dx * dx;
    inlets.feed(water);
    EXPECT_EQ(water.size(), 41u);
    EXPECT_DOUBLE_EQ(inlets.massIn(), 0);
    // The flow's particle (index 0 now) moves back into the buffer; high above the level too.
    ASSERT_EQ(water.field<label>("inlet")[0], 0);
    water.position()[0] = Vector2(-0.001, 0.25);
    inlets.feed(water);
    EXPECT_EQ(water.size(), 40u);
    EXPECT_NEAR(inlets.massIn(), -rho * dx * dx, 1e-12);
}

// A level inlet moves with the mean normal velocity of the flow's water within the kernel
// support of its plane (here 0.3 and 0.5: 0.4), and stands still when that water moves away
// from it (an inlet does not take water back).
TEST(Inlets, LevelInletMovesWithTheWaterBesideIt)
{
    Inlets<2> inlets = read(caseWith("inletLevel", "sea { type level; buffer { min (-0.04 0); max (0 0.3); } direction (1 0); level 0.1; }"));
    ParticleSet<2> water = emptyWater();
    water.append(3);
    water.position()[0] = Vector2(0.005, 0.05);
    water.position()[1] = Vector2(0.015, 0.05);
    water.position()[2] = Vector2(0.2, 0.05);  // beyond the support: not counted
    auto& u = water.field<Vector2>("U");
    u[0] = Vector2(0.3, 0.1), u[1] = Vector2(0.5, 0), u[2] = Vector2(5, 0);
    inlets.feed(water);
    for (std::size_t a = 0; a < water.size(); ++a)
        if (inlets.imposed().imposed[a])
        {
            ASSERT_NEAR(inlets.imposed().velocity[a].x(), 0.4, 1e-12);
        }
    u[0] = u[1] = Vector2(-0.2, 0);
    inlets.feed(water);
    for (std::size_t a = 0; a < water.size(); ++a)
        if (inlets.imposed().imposed[a])
        {
            ASSERT_EQ(inlets.imposed().velocity[a].x(), 0);
        }
}

TEST(Inlets, BadEntriesAreRefused)
{
    const auto error = [](const std::string& name, const std::string& inlet) { return errorOf([&] { read(caseWith(name, inlet)); }); };
    const std::string noBuffer = error("inletBad1", "in { type velocity; direction (1 0); velocity 1; }");
    EXPECT_NE(noBuffer.find("constant/openBoundaries"), std::string::npos) << noBuffer;
    EXPECT_NE(noBuffer.find("inlets.in"), std::string::npos) << noBuffer;
    EXPECT_NE(noBuffer.find("buffer"), std::string::npos) << noBuffer;
    const std::string badType = error("inletBad2", "in { type levle; buffer { min (-0.04 0); max (0 1); } direction (1 0); level 0.1; }");
    EXPECT_NE(badType.find("(velocity level)"), std::string::npos) << badType;
    const std::string diagonal = error("inletBad3", "in { type level; buffer { min (-0.04 0); max (0 1); } direction (1 1); level 0.1; }");
    EXPECT_NE(diagonal.find("axis direction"), std::string::npos) << diagonal;
    const std::string shallow = error("inletBad4", "in { type level; buffer { min (-0.02 0); max (0 1); } direction (1 0); level 0.1; }");
    EXPECT_NE(shallow.find("kernel support plus a spacing"), std::string::npos) << shallow;
    const std::string high = error("inletBad7", "in { type level; buffer { min (-0.04 0); max (0 0.2); } direction (1 0); level 0.3; }");
    EXPECT_NE(high.find("no higher than the buffer's top"), std::string::npos) << high;
    const std::string still = error("inletBad5", "in { type velocity; buffer { min (-0.04 0); max (0 1); } direction (1 0); velocity 0; }");
    EXPECT_NE(still.find("a speed > 0"), std::string::npos) << still;
    const std::string dry = error("inletBad6", "in { type level; buffer { min (-0.04 0.2); max (0 1); } direction (1 0); level 0.1; }");
    EXPECT_NE(dry.find("below the level"), std::string::npos) << dry;
}
