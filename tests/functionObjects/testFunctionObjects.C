// The function objects on small cases with known answers: a probe in hydrostatic water reads
// rho g (H - y), a gauge the water's depth (spray above it aside), front the farthest bin that
// holds enough particles, grainStatistics and porosityStatistics the sums by hand; writeControl decides which steps
// write; the files have OpenFOAM's place and a header naming the columns; bad entries are
// refused naming the file, the entry and the valid choices. (The forces on a tank's walls come
// from a whole ISPH run: tutorials/hydrostaticTank checks them against 1/2 rho g H^2.)

#include "FunctionObjectList.H"
#include "sampling/WaterSampler.H"
#include "testHelpers.H"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace sphdem;
using namespace sphdem::test;

namespace
{
const double rho = 1000, g = 9.81, dx = 2.5e-3, h = 1.3 * dx, H = 40 * dx, L = 40 * dx;

// Still water to H on a lattice over [0, L], hydrostatic pressure, and a velocity u = (0.1 + y, 0).
ParticleSet<2> water()
{
    ParticleSet<2> w("water", ParticleKind::fluid);
    auto& m = w.addField<scalar>("mass");
    auto& p = w.addField<scalar>("p");
    auto& u = w.addField<Vector2>("U");
    const int nx = int(L / dx), ny = int(H / dx);
    w.append(std::size_t(nx * ny));
    for (int k = 0; k < nx * ny; ++k)
    {
        const Vector2 x((k % nx + 0.5) * dx, (k / nx + 0.5) * dx);
        w.position()[std::size_t(k)] = x;
        m[std::size_t(k)] = rho * dx * dx;
        p[std::size_t(k)] = rho * g * (H - x.y());
        u[std::size_t(k)] = Vector2(0.1 + x.y(), 0);
    }
    return w;
}

// Three layers of wall particles under the floor.
ParticleSet<2> floorWall()
{
    ParticleSet<2> w("floor", ParticleKind::wall);
    std::vector<Vector2> x;
    for (int layer = 0; layer < 3; ++layer)
        for (int k = -3; k < int(L / dx) + 3; ++k) x.emplace_back((k + 0.5) * dx, -(layer + 0.5) * dx);
    w.append(x.size());
    w.position() = x;
    return w;
}

RunState<2> stateOf(const ParticleSet<2>* w, const std::vector<const ParticleSet<2>*>& walls = {}, const ParticleSet<2>* grains = nullptr)
{
    RunState<2> s;
    s.water = w, s.grains = grains, s.wallSets = walls;
    s.smoothingLength = h, s.spacing = dx, s.rho = rho, s.gravity = Vector2(0, -g);
    return s;
}

// The functions dictionary of a controlDict, and its function objects writing under `dir`.
FunctionObjectList<2> functions(const std::string& text, const std::filesystem::path& dir, PhaseTimers& timers)
{
    const Dictionary controlDict = Dictionary::parse("functions { " + text + " }", "system/controlDict");
    return FunctionObjectList<2>(controlDict, {dir, "0"}, timers);
}

// The numbers of a .dat file, one row per line; the header's lines into `header`.
std::vector<std::vector<double>> readDat(const std::filesystem::path& file, std::vector<std::string>* header = nullptr)
{
    std::ifstream in(file);
    std::vector<std::vector<double>> rows;
    for (std::string line; std::getline(in, line);)
    {
        if (line.rfind("#", 0) == 0)
        {
            if (header) header->push_back(line);
            continue;
        }
        std::istringstream is(line);
        std::vector<double> row;
        for (std::string v; is >> v;) row.push_back(v == "nan" || v == "-nan" ? std::nan("") : std::stod(v));
        rows.push_back(row);
    }
    return rows;
}

// A written row against the values by hand, time (column 0) aside, to the 9 significant digits
// the file holds.
void expectRow(const std::vector<double>& row, const std::vector<double>& expected)
{
    ASSERT_EQ(row.size(), expected.size());
    for (std::size_t k = 1; k < expected.size(); ++k) EXPECT_NEAR(row[k], expected[k], 1e-8 * std::abs(expected[k])) << "column " << k;
}
}  // namespace

// Shepard interpolation reproduces a linear field where the lattice is symmetric about the probe
// (round-off: 1e-9 of rho g H) and within 0.5% of it off the lattice's symmetry; a probe above the
// water reads nan; beside the floor the walls count as filled, so the probe is under water.
TEST(FunctionObjects, ProbesReadHydrostaticWater)
{
    const auto dir = scratchDirectory("probes");
    const ParticleSet<2> w = water(), floor = floorWall();
    PhaseTimers timers;
    auto list = functions("probes1 { type probes; fields (p U); probeLocations ((0.05 0.05) (0.0512 0.0437) (0.05 0.13) (0.05 0.001)); }", dir, timers);
    RunState<2> s = stateOf(&w, {&floor});
    list.start(s);
    s.time = 0.5, s.timeIndex = 1;
    list.execute(s);
    std::vector<std::string> header;
    const auto rows = readDat(dir / "postProcessing" / "probes1" / "0" / "probes1.dat", &header);
    ASSERT_EQ(rows.size(), 1u);
    ASSERT_EQ(rows[0].size(), 1u + 4 * 3);
    EXPECT_NE(header.back().find("p(0)\tUx(0)\tUy(0)"), std::string::npos) << header.back();
    const double scale = rho * g * H;
    EXPECT_NEAR(rows[0][0], 0.5, 1e-12);
    EXPECT_NEAR(rows[0][1], rho * g * (H - 0.05), 1e-9 * scale);
    EXPECT_NEAR(rows[0][2], 0.15, 1e-9);
    EXPECT_NEAR(rows[0][4], rho * g * (H - 0.0437), 5e-3 * scale);
    EXPECT_NEAR(rows[0][5], 0.1 + 0.0437, 5e-3);
    EXPECT_TRUE(std::isnan(rows[0][7]) && std::isnan(rows[0][8]) && std::isnan(rows[0][9]));
    EXPECT_FALSE(std::isnan(rows[0][10])) << "the floor's wall particles fill the kernel's lower half";
}

// On a flat lattice surface the water's share of the kernel crosses 1/2 at the surface itself:
// the gauge reads H to the bisection's 0.01 dx plus the lattice's Shepard error (bound 0.05 dx).
// A drop of spray 10 dx above the water does not move it; a gauge beyond the water reads 0.
TEST(FunctionObjects, WaterLevelIsTheDepth)
{
    const auto dir = scratchDirectory("waterLevel");
    ParticleSet<2> w = water();
    const ParticleSet<2> floor = floorWall();
    const std::size_t drop = w.append(1);
    w.position()[drop] = Vector2(0.05, H + 10 * dx);
    w.field<scalar>("mass")[drop] = rho * dx * dx;
    PhaseTimers timers;
    auto list = functions("gauges { type waterLevel; locations ((0.05 0) (0.0213 0) (0.3 0)); }", dir, timers);
    RunState<2> s = stateOf(&w, {&floor});
    list.start(s);
    list.execute(s);
    const auto rows = readDat(dir / "postProcessing" / "gauges" / "0" / "gauges.dat");
    ASSERT_EQ(rows.size(), 1u);
    std::cout << "gauges: " << rows[0][1] << ", " << rows[0][2] << " (H " << H << ")\n";
    EXPECT_NEAR(rows[0][1], H, 0.05 * dx);
    EXPECT_NEAR(rows[0][2], H, 0.05 * dx);
    EXPECT_EQ(rows[0][3], 0);
}

// Under a jet: a slab of water four rows thick 10 dx above the layer (an overturning tongue). The
// default mode reads the layer on the bed, H; mode top reads the slab's upper face, H + 14 dx (the
// same lattice-surface bound, 0.05 dx), as an ultrasonic gauge above the water would.
TEST(FunctionObjects, WaterLevelTopModeReadsTheUpperFaceOfAJet)
{
    const auto dir = scratchDirectory("waterLevelTop");
    ParticleSet<2> w = water();
    const ParticleSet<2> floor = floorWall();
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 20; ++col)
        {
            const std::size_t i = w.append(1);
            w.position()[i] = Vector2(0.04 + (col + 0.5) * dx, H + (10 + row + 0.5) * dx);
            w.field<scalar>("mass")[i] = rho * dx * dx;
        }
    PhaseTimers timers;
    auto list = functions("bed { type waterLevel; locations ((0.05 0)); }\n"
                          "top { type waterLevel; locations ((0.05 0)); mode top; }", dir, timers);
    RunState<2> s = stateOf(&w, {&floor});
    list.start(s);
    list.execute(s);
    const auto bed = readDat(dir / "postProcessing" / "bed" / "0" / "bed.dat");
    const auto top = readDat(dir / "postProcessing" / "top" / "0" / "top.dat");
    ASSERT_EQ(bed.size(), 1u);
    ASSERT_EQ(top.size(), 1u);
    EXPECT_NEAR(bed[0][1], H, 0.05 * dx);
    EXPECT_NEAR(top[0][1], H + 14 * dx, 0.05 * dx);
}

// 50 particles in a block to x = 0.1 and two strays at 0.13 and 0.2: with bins of 0.01 and
// three particles needed, the front is the block's bin edge 0.1; max is the farthest stray.
TEST(FunctionObjects, FrontIgnoresStrays)
{
    const auto dir = scratchDirectory("front");
    ParticleSet<2> w("water", ParticleKind::fluid);
    w.append(52);
    for (int k = 0; k < 50; ++k) w.position()[std::size_t(k)] = Vector2(0.002 * k + 0.001, 0.01);
    w.position()[50] = Vector2(0.13, 0.0), w.position()[51] = Vector2(0.2, 0.0);
    PhaseTimers timers;
    auto list = functions("waterFront { type front; set water; direction (2 0); binWidth 0.01; }", dir, timers);
    RunState<2> s = stateOf(&w);
    list.execute(s);
    const auto rows = readDat(dir / "postProcessing" / "waterFront" / "0" / "waterFront.dat");
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_NEAR(rows[0][1], 0.1, 1e-12);
    EXPECT_NEAR(rows[0][2], 0.2, 1e-12);
}

// 100 grains of 1 g at x = 0.5, 1.5, ... 99.5 mm and one of 5 g far ahead at 0.5 m: with
// massFraction 0.06 the front is where 6% of the 105 g (6.3 g) lies beyond, the grain at 98.5 mm
// (5 g + 1 g beyond it is 6 g < 6.3 g; with the one before, 7 g); in the box x < 20 mm, along
// (0 1), the highest grain there (the grains rise 1 mm each: x = 19.5 mm at y = 19.5 mm).
TEST(FunctionObjects, FrontByMassFractionAndInABox)
{
    const auto dir = scratchDirectory("frontMass");
    ParticleSet<2> grains("beads", ParticleKind::grain);
    auto& m = grains.addField<scalar>("mass");
    grains.addField<scalar>("d", 1e-3);
    grains.append(101);
    for (std::size_t k = 0; k < 100; ++k) grains.position()[k] = Vector2((double(k) + 0.5) * 1e-3, (double(k) + 0.5) * 1e-3), m[k] = 1e-3;
    grains.position()[100] = Vector2(0.5, 0), m[100] = 5e-3;
    PhaseTimers timers;
    auto list = functions("deposit { type front; set grains; direction (1 0); massFraction 0.06; }\n"
                          "top { type front; set grains; direction (0 1); box { min (-1 -1); max (0.02 1); } }", dir, timers);
    RunState<2> s = stateOf(nullptr, {}, &grains);
    list.execute(s);
    const auto deposit = readDat(dir / "postProcessing" / "deposit" / "0" / "deposit.dat");
    const auto top = readDat(dir / "postProcessing" / "top" / "0" / "top.dat");
    ASSERT_EQ(deposit.size(), 1u);
    EXPECT_NEAR(deposit[0][1], 98.5e-3, 1e-12);
    EXPECT_NEAR(deposit[0][2], 0.5, 1e-12);
    EXPECT_NEAR(top[0][2], 19.5e-3, 1e-12);
}

// Gauges on a uniform line (start and end included) read the depth as listed ones do.
TEST(FunctionObjects, UniformGaugeLine)
{
    const auto dir = scratchDirectory("waterLevelLine");
    ParticleSet<2> w = water();
    const ParticleSet<2> floor = floorWall();
    PhaseTimers timers;
    auto list = functions("line { type waterLevel; uniform { start (0.0125 0); end (0.0875 0); nPoints 4; } }", dir, timers);
    RunState<2> s = stateOf(&w, {&floor});
    list.start(s);
    list.execute(s);
    const std::string header = [&] {
        std::ifstream in(dir / "postProcessing" / "line" / "0" / "line.dat");
        std::stringstream ss;
        ss << in.rdbuf();
        return ss.str();
    }();
    EXPECT_NE(header.find("Gauge 3 (0.0875"), std::string::npos) << header;
    const auto rows = readDat(dir / "postProcessing" / "line" / "0" / "line.dat");
    ASSERT_EQ(rows.size(), 1u);
    ASSERT_EQ(rows[0].size(), 5u);
    for (std::size_t k = 1; k < 5; ++k) EXPECT_NEAR(rows[0][k], H, 0.05 * dx) << "gauge " << k - 1;
}

// Two grains, by hand (to the 9 significant digits the file holds): count 2, mean velocity (1, 0.5), max speed sqrt(5), kinetic energy
// 1/2 (1e-3 * 5 + 3e-3 * 0) = 2.5e-3 J, centre of mass (0.75, 0.25) (masses 1 : 3).
TEST(FunctionObjects, GrainStatisticsByHand)
{
    const auto dir = scratchDirectory("grainStatistics");
    ParticleSet<2> grains("beads", ParticleKind::grain);
    auto& m = grains.addField<scalar>("mass");
    auto& u = grains.addField<Vector2>("U");
    grains.append(2);
    grains.position() = {Vector2(0, 1), Vector2(1, 0)};
    m = {1e-3, 3e-3};
    u = {Vector2(2, 1), Vector2(0, 0)};
    PhaseTimers timers;
    auto list = functions("beads { type grainStatistics; }", dir, timers);
    RunState<2> s = stateOf(nullptr, {}, &grains);
    s.grainRotationalEnergy = [] { return 0.25; };
    list.execute(s);
    const auto rows = readDat(dir / "postProcessing" / "beads" / "0" / "beads.dat");
    ASSERT_EQ(rows.size(), 1u);
    expectRow(rows[0], {0, 2, 1, 0.5, std::sqrt(5.0), 2.5e-3, 0.25, 0.75, 0.25});
}

// Four water particles, eps 1, 0.5, 0.35 and 0.35 (masses scaled by eps as the coupling does),
// with the floor 0.35: min 0.35, three porous with mean 0.4, two at the floor holding 0.7 of the
// 2.2 units of mass; with no floor (clear water, a fixed medium) the floor's columns read nan.
TEST(FunctionObjects, PorosityStatisticsCountTheWaterAtTheFloor)
{
    const auto dir = scratchDirectory("porosityStatistics");
    ParticleSet<2> w("water", ParticleKind::fluid);
    auto& m = w.addField<scalar>("mass");
    auto& eps = w.addField<scalar>("porosity");
    w.append(4);
    eps = {1, 0.5, 0.35, 0.35};
    m = {1, 0.5, 0.35, 0.35};
    PhaseTimers timers;
    auto list = functions("porosity { type porosityStatistics; }", dir, timers);
    RunState<2> s = stateOf(&w, {});
    s.porosityFloor = 0.35;
    list.execute(s);
    s.porosityFloor = std::nan(""), s.timeIndex = 1, s.time = 1;
    list.execute(s);
    const auto rows = readDat(dir / "postProcessing" / "porosity" / "0" / "porosity.dat");
    ASSERT_EQ(rows.size(), 2u);
    expectRow(rows[0], {0, 0.35, 3, 0.4, 2, 0.7 / 2.2});
    EXPECT_TRUE(std::isnan(rows[1][4]) && std::isnan(rows[1][5]));
    EXPECT_NEAR(rows[1][1], 0.35, 1e-9);
}

// timeStep every 3 steps writes steps 3 and 6 of 1..7; runTime every 0.1 s, stepping 0.03 s,
// writes the first step and then the first step past each tenth (0.03, 0.12, 0.21); onEnd the
// last step only; writeTime where the fields are written.
TEST(FunctionObjects, WriteControlPicksTheSteps)
{
    const auto dir = scratchDirectory("writeControl");
    ParticleSet<2> grains("beads", ParticleKind::grain);
    grains.addField<scalar>("mass");
    grains.addField<Vector2>("U");
    PhaseTimers timers;
    auto list = functions("a { type grainStatistics; writeControl timeStep; writeInterval 3; }"
                          "b { type grainStatistics; writeControl runTime; writeInterval 0.1; }"
                          "c { type grainStatistics; writeControl onEnd; }"
                          "d { type grainStatistics; writeControl writeTime; }",
                          dir, timers);
    RunState<2> s = stateOf(nullptr, {}, &grains);
    for (long k = 1; k <= 7; ++k)
    {
        s.timeIndex = k, s.time = 0.03 * double(k), s.lastStep = k == 7, s.writeTime = k == 5 || k == 7;
        list.execute(s);
    }
    const auto times = [&](const char* name) {
        std::vector<double> t;
        for (const auto& row : readDat(dir / "postProcessing" / name / "0" / (std::string(name) + ".dat"))) t.push_back(row[0]);
        return t;
    };
    const auto near = [](const std::vector<double>& a, const std::vector<double>& b) {
        if (a.size() != b.size()) return false;
        for (std::size_t k = 0; k < a.size(); ++k)
            if (std::abs(a[k] - b[k]) > 1e-12) return false;
        return true;
    };
    EXPECT_TRUE(near(times("a"), {0.09, 0.18}));
    EXPECT_TRUE(near(times("b"), {0.03, 0.12, 0.21}));
    EXPECT_TRUE(near(times("c"), {0.21}));
    EXPECT_TRUE(near(times("d"), {0.15, 0.21}));
}

// Bad entries stop the run before its first step, naming the file, the entry and the choices.
TEST(FunctionObjects, BadEntriesAreRefused)
{
    const auto dir = scratchDirectory("badFunctions");
    PhaseTimers timers;
    const std::string unknownType = errorOf([&] { functions("f { type probe; }", dir, timers); });
    EXPECT_NE(unknownType.find("system/controlDict"), std::string::npos) << unknownType;
    EXPECT_NE(unknownType.find("did you mean 'probes'"), std::string::npos) << unknownType;
    EXPECT_NE(unknownType.find("(forces front grainStatistics porosityStatistics probes waterLevel)"), std::string::npos) << unknownType;
    const std::string field = errorOf([&] { functions("f { type probes; fields (p T); probeLocations ((0 0)); }", dir, timers); });
    EXPECT_NE(field.find("functions.f.fields"), std::string::npos) << field;
    EXPECT_NE(field.find("(U p porosity)"), std::string::npos) << field;
    const std::string control = errorOf([&] { functions("f { type front; set water; direction (1 0); writeControl sometimes; }", dir, timers); });
    EXPECT_NE(control.find("onEnd"), std::string::npos) << control;
    const std::string direction = errorOf([&] { functions("f { type front; set water; direction (0 0); }", dir, timers); });
    EXPECT_NE(direction.find("non-zero direction"), std::string::npos) << direction;
    const std::string plain = errorOf([&] { functions("f 1;", dir, timers); });
    EXPECT_NE(plain.find("function object dictionary"), std::string::npos) << plain;

    const ParticleSet<2> floor = floorWall();
    auto forces = functions("f { type forces; sets (flor); }", dir, timers);
    const std::string set = errorOf([&] { forces.start(stateOf(nullptr, {&floor})); });
    EXPECT_NE(set.find("did you mean 'floor'"), std::string::npos) << set;
    EXPECT_NE(set.find("(floor)"), std::string::npos) << set;
    auto dem = functions("f { type forces; demWalls (gate); }", dir, timers);
    RunState<2> s = stateOf(nullptr, {&floor});
    s.grainsOnWall = [](const std::string& name) -> Vector2 { throw FatalError("the DEM has no wall '" + name + "' (constant/demProperties walls: (left right))"); };
    const std::string wall = errorOf([&] { dem.start(s); });
    EXPECT_NE(wall.find("functions.f.demWalls"), std::string::npos) << wall;
    EXPECT_NE(wall.find("(left right)"), std::string::npos) << wall;
    EXPECT_FALSE(std::filesystem::exists(dir / "postProcessing")) << "nothing is written before a first measurement";
}

// The walls count as filled space: on the floor (0.2 dx above it) the water fills 0.62 of the
// kernel, with the floor's wall particles its share of the rest is 1 (bound 2%, the lattice's
// Shepard error; measured 0.992); without them it is 0.62, so the test tells the two apart.
TEST(FunctionObjects, WallsCountAsFilledSpaceInTheSampler)
{
    const ParticleSet<2> w = water(), floor = floorWall();
    const Vector2 x(0.05, 0.2 * dx);
    const double withWalls = WaterSampler<2>(w, h, rho, {&floor}, dx * dx).at(x).wet;
    const double without = WaterSampler<2>(w, h, rho).at(x).wet;
    std::cout << "water's share of the kernel 0.2 dx above the floor: " << withWalls << " with the walls, " << without << " without\n";
    EXPECT_NEAR(withWalls, 1, 0.02);
    EXPECT_LT(without, 0.8);
}

// Every type adds itself to the tables of both dimensions from its own file; an unknown type is
// answered with that table.
TEST(FunctionObjects, TypesAreTheRegisteredTable)
{
    const std::vector<std::string> types{"forces", "front", "grainStatistics", "porosityStatistics", "probes", "waterLevel"};
    EXPECT_EQ(FunctionObject<2>::Table::names(), types);
    EXPECT_EQ(FunctionObject<3>::Table::names(), types);
    EXPECT_EQ(FunctionObject<2>::names(), types);
    const Dictionary d = Dictionary::parse("type front2;", "system/controlDict");
    const std::string e = errorOf([&] { FunctionObject<3>::New("f", d, {".", "0"}); });
    EXPECT_NE(e.find("(did you mean 'front'?). Valid function object types are: " + listNames(types)), std::string::npos) << e;
}
