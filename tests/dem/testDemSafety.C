// Stiff contacts, bad input and grains that leave the domain: refused with a message that names
// the file, entry and limit, or bounded, never NaN.

#include "DemTestCase.H"
#include "error/NonFiniteState.H"
#include "walls/PlaneWall.H"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

using namespace sphdem;
using namespace sphdem::test;

namespace
{

const double d = 2.7e-3;

std::string stiffCase(double k, double e, const std::string& extra = "")
{
    const std::string p = "{ stiffness " + std::to_string(k) + "; restitution " + std::to_string(e) + "; friction 0.5; }\n";
    return "grainGrain " + p + "grainWall " + p +
           "walls { tank { type box; min (0 0 0); max (0.02 0.02 0.1); side inside; } }\n" + extra;
}

// 64 grains in columns of four, touching, thrown at 1 m/s onto the floor of a small box
// (jittered so that they also collide sideways): a fast impact of a packed group.
const double impact = 1.0;
void pour(DemTestCase<3>& c)
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> jitter(-0.1e-3, 0.1e-3);
    for (int i = 0; i < 64; ++i)
        c.add(vec(0.004 + (i % 4) * 0.0035 + jitter(rng), 0.004 + (i / 4 % 4) * 0.0035 + jitter(rng),
                  d / 2 + 1e-5 + (i / 16) * d), d, vec(jitter(rng) * 1e3, jitter(rng) * 1e3, -impact));
}

}  // namespace

TEST(DemSafety, HandSetStepAboveContactLimitIsRefused)
{
    DemTestCase<3> c;
    pour(c);
    const std::string message = errorOf([&] { c.start(stiffCase(1e8, 0.5, "deltaT 1e-5;\n"), vec(0, 0, -9.81)); });
    EXPECT_NE(message.find("demProperties"), std::string::npos) << message;
    EXPECT_NE(message.find("deltaT"), std::string::npos) << message;
    EXPECT_NE(message.find("exceeds the safe DEM step"), std::string::npos) << message;
    EXPECT_NE(message.find("k_n = 1e+08 N/m"), std::string::npos) << message;
}

// With the automatic step (t_c / 50) very stiff and very dissipative contacts stay bounded: no
// grain faster than it was thrown (plus 20% for the sideways jitter and the jostling in the
// pack), overlaps below 0.1% of d (an impact at 1 m/s compresses by v sqrt(m/k) = 2e-4 d at
// k_n = 1e8), no NaN. 2 ms is several hundred contact times at these stiffnesses.
TEST(DemSafety, StiffContactsStayBoundedWithAutomaticStep)
{
    for (const auto& [k, e] : {std::pair{1e8, 0.5}, {1e9, 0.01}})
    {
        DemTestCase<3> c;
        pour(c);
        DemSolver<3>& s = c.start(stiffCase(k, e), vec(0, 0, -9.81));
        const double vMax = 1.2 * impact;
        double fastest = 0, deepest = 0;
        for (int n = 0; n < 20; ++n)
        {
            s.advance(k > 1e8 ? 0.5e-4 : 1e-4);
            fastest = std::max(fastest, s.maxSpeed());
            deepest = std::max(deepest, s.maxOverlapRatio());
        }
        EXPECT_LT(fastest, vMax) << "k_n " << k << ", e " << e;
        EXPECT_LT(deepest, 1e-3) << "k_n " << k << ", e " << e;
        for (const auto& x : c.grains.position()) ASSERT_TRUE(x.allFinite());
    }
}

TEST(DemSafety, BadPropertiesNameEntryAndExpectation)
{
    DemTestCase<3> c;
    c.add(vec(0.01, 0.01, 0.01), d);
    const auto error = [&](const std::string& text) { return errorOf([&] { c.start(text); }); };
    const std::string ok = "grainGrain { stiffness 1e3; restitution 0.5; friction 0.3; }\n";
    std::string m = error("contactModel { normal hooke; }\n" + ok);
    EXPECT_NE(m.find("Unknown normal contact law type 'hooke'"), std::string::npos) << m;
    EXPECT_NE(m.find("(linear hertz)"), std::string::npos) << m;
    m = error("contactModel { normal linear; tangential mindlin; }\n" + ok);
    EXPECT_NE(m.find("tangential mindlin needs normal hertz"), std::string::npos) << m;
    m = error("grainGrain { stiffness 1e3; restitution 1.5; }\n");
    EXPECT_NE(m.find("grainGrain.restitution"), std::string::npos) << m;
    EXPECT_NE(m.find("(0, 1]"), std::string::npos) << m;
    m = error("grainGrain { stiffness 1e3; restitution 0.5; friction -0.1; }\n");
    EXPECT_NE(m.find("friction coefficient >= 0"), std::string::npos) << m;
    m = error("grainGrain { restitution 0.5; }\n");
    EXPECT_NE(m.find("either 'stiffness'"), std::string::npos) << m;
    m = error("grainWall { stiffness 1e3; restitution 0.5; }\n");
    EXPECT_NE(m.find("'grainGrain' is missing"), std::string::npos) << m;
    m = error(ok + "stepsPerCollision 5;\n");
    EXPECT_NE(m.find("at least 10 steps"), std::string::npos) << m;
    m = error(ok + "walls { w { type cone; } }\n");
    EXPECT_NE(m.find("Unknown wall type 'cone'"), std::string::npos) << m;
    EXPECT_NE(m.find("(box plane triSurfaceMesh)"), std::string::npos) << m;
    m = error(ok + "walls { w { type plane; point (0 0 0); normal (0 0 1); } }\n");
    EXPECT_NE(m.find("'grainWall' is missing"), std::string::npos) << m;
    m = error(ok + "walls { w { type triSurfaceMesh; file missing.stl; grainWall { stiffness 1e3; restitution 0.5; } } }\n");
    EXPECT_NE(m.find("entry 'walls.w.file': "), std::string::npos) << m;
    EXPECT_NE(m.find("missing.stl not found"), std::string::npos) << m;
}

// A grain thrown out of the bounds: logged by id in postProcessing/lostGrains/0/lostGrains.dat,
// then the run stops (onExit stop, the default) or goes on without it (onExit remove).
TEST(DemSafety, GrainsLeavingTheBoundsAreLoggedThenStopOrRemoved)
{
    for (const std::string action : {"stop", "remove"})
    {
        const auto dir = scratchDirectory("lostGrains_" + action);
        DemTestCase<3> c;
        c.add(vec(0.01, 0.01, 0.01), d);
        c.add(vec(0.01, 0.01, 0.02), d, vec(0, 0, 1.0));  // id 1 flies up through the top
        DemSolver<3>& s = c.start("grainGrain { stiffness 1e3; restitution 0.5; }\nbounds { min (0 0 0); max (0.02 0.02 0.03); "
                                  "onExit " + action + "; }\n", vec(0, 0, 0), dir);
        const std::string m = errorOf([&] { s.advance(0.02); });
        const auto log = dir / "postProcessing" / "lostGrains" / "0" / "lostGrains.dat";
        ASSERT_TRUE(std::filesystem::exists(log)) << m;
        std::ifstream in(log);
        std::string header1, header2, line;
        std::getline(in, header1), std::getline(in, header2), std::getline(in, line);
        EXPECT_EQ(line.substr(line.find(' ') + 1, 2), "1 ") << line;
        if (action == "stop")
        {
            EXPECT_NE(m.find("1 grain(s) left the bounds (ids 1,"), std::string::npos) << m;
            EXPECT_NE(m.find("onExit"), std::string::npos) << m;
        }
        else
        {
            EXPECT_EQ(m, "");
            EXPECT_EQ(c.grains.size(), 1u);
            EXPECT_EQ(c.grains.id()[0], 0);
        }
        std::filesystem::remove_all(dir);
    }
}

// A grain given a non-finite load: the advance throws NonFiniteState for its set naming it, with
// the grain put back at a finite position (the last neighbour-list build's), so the error
// snapshot can show where it was.
TEST(DemSafety, NonFiniteLoadNamesTheGrain)
{
    DemTestCase<2> c;
    c.add(vec(0, 0.01), 2.7e-3);
    c.add(vec(0.01, 0.01), 2.7e-3);
    DemSolver<2>& s = c.start("contactModel { normal linear; tangential none; }\ngrainGrain { stiffness 1000; restitution 0.5; }\n");
    GrainLoads<2> loads;
    loads.force = {vec(0, 0), vec(std::nan(""), 0)};
    try
    {
        s.advance(1e-4, &loads);
        FAIL() << "no NonFiniteState";
    }
    catch (const NonFiniteState& e)
    {
        EXPECT_EQ(e.set(), "grains");
        ASSERT_EQ(e.particles().size(), 1u) << e.what();
        EXPECT_EQ(c.grains.id()[e.particles()[0]], 1) << e.what();
        EXPECT_TRUE(c.grains.position()[e.particles()[0]].allFinite());
    }
}

// Every wall type adds itself to the tables of both dimensions from its own file; a missing or
// unknown type is answered with that table.
TEST(DemSafety, WallTypesAreTheRegisteredTable)
{
    const std::vector<std::string> types{"box", "plane", "triSurfaceMesh"};
    EXPECT_EQ(Wall<2>::Table::names(), types);
    EXPECT_EQ(Wall<3>::Table::names(), types);
    EXPECT_EQ(Wall<3>::typeNames(), types);
    const Dictionary plane = Dictionary::parse("type plane; point (0 0 0); normal (0 0 1);", "constant/demProperties");
    EXPECT_NE(dynamic_cast<PlaneWall<3>*>(Wall<3>::New("floor", plane, ".").get()), nullptr);
    std::string m = sphdem::test::errorOf([] { Wall<2>::New("w", Dictionary::parse("type planes;", "d"), "."); });
    EXPECT_NE(m.find("(did you mean 'plane'?). Valid wall types are: " + listNames(types)), std::string::npos) << m;
    m = sphdem::test::errorOf([] { Wall<2>::New("w", Dictionary::parse("point (0 0);", "d"), "."); });
    EXPECT_NE(m.find("expected one of " + listNames(types)), std::string::npos) << m;
}

// The contact laws stay compile-time composed; each law family's names are one table, which both
// the selection and its error list are read from.
TEST(DemSafety, ContactLawNamesAreTheirTables)
{
    const auto names = [](const auto& table) {
        std::vector<std::string> n;
        for (const auto& item : table) n.push_back(item.first);
        return n;
    };
    const auto error = [](const std::string& entry) {
        return sphdem::test::errorOf([&] { ContactModel::read(Dictionary::parse("contactModel { " + entry + " }", "d")); });
    };
    EXPECT_EQ(names(normalLawNames()), (std::vector<std::string>{"linear", "hertz"}));
    EXPECT_NE(error("normal hooke;").find("types are: " + listNames(names(normalLawNames()))), std::string::npos);
    EXPECT_EQ(names(tangentialLawNames()), (std::vector<std::string>{"none", "linear", "mindlin"}));
    EXPECT_NE(error("tangential slip;").find("types are: " + listNames(names(tangentialLawNames()))), std::string::npos);
    EXPECT_EQ(names(rollingLawNames()), (std::vector<std::string>{"none", "constantTorque", "viscous"}));
    EXPECT_NE(error("rolling spin;").find("types are: " + listNames(names(rollingLawNames()))), std::string::npos);
    EXPECT_EQ(ContactModel::read(Dictionary::parse("contactModel { normal hertz; rolling viscous; }", "d")).describe(),
              "normal hertz, tangential mindlin, rolling viscous");
}
