// constant/couplingProperties: defaults, the refusal of a buoyancy counted twice, of a coupling
// length too short for a kernel to hold enough grains and of a porosity floor outside (0, 1), each
// naming the file; and Archimedes' buoyancy, when chosen instead of the pressure gradient, equal
// to it in still water.

#include "CouplingSettings.H"
#include "exchange/GrainFluidExchange.H"
#include "testHelpers.H"

#include <gtest/gtest.h>

using namespace sphdem;
using namespace sphdem::test;

namespace
{
CouplingSettings parse(const std::string& text)
{
    return CouplingSettings::parse(Dictionary::parse(text, "constant/couplingProperties"));
}
}  // namespace

TEST(CouplingSettings, DefaultsAndRefusals)
{
    const CouplingSettings s = parse("dragModel DiFelice;");
    EXPECT_EQ(s.couplingLengthRatio, 3);
    EXPECT_EQ(s.minPorosity, 0.2);
    EXPECT_TRUE(s.pressureGradientForce);
    EXPECT_FALSE(s.archimedesBuoyancy);
    const std::string twice = errorOf([] { parse("dragModel DiFelice; forces { buoyancy yes; }"); });
    EXPECT_NE(twice.find("constant/couplingProperties"), std::string::npos) << twice;
    EXPECT_NE(twice.find("twice"), std::string::npos) << twice;
    EXPECT_NO_THROW(parse("dragModel DiFelice; forces { pressureGradient no; buoyancy yes; }"));
    const std::string shortLength = errorOf([] { parse("dragModel DiFelice; couplingLength 1;"); });
    EXPECT_NE(shortLength.find("couplingLength"), std::string::npos) << shortLength;
    const std::string floor = errorOf([] { parse("dragModel DiFelice; minPorosity 1.2;"); });
    EXPECT_NE(floor.find("minPorosity"), std::string::npos) << floor;
    const std::string missing = errorOf([] { parse("couplingLength 3;"); });
    EXPECT_NE(missing.find("dragModel"), std::string::npos) << missing;
}

// A grain deep in still water (hydrostatic p on a lattice): the pressure-gradient force and
// Archimedes' buoyancy agree (the least-squares gradient of a linear field is exact: 1e-9).
TEST(CouplingSettings, ArchimedesEqualsThePressureForceInStillWater)
{
    const double rho = 1000, g = 9.81, dx = 3e-3, d = 2.7e-3, H = 0.06;
    ParticleSet<2> water("water", ParticleKind::fluid);
    auto& m = water.addField<scalar>("mass");
    auto& p = water.addField<scalar>("p");
    water.addField<Vector2>("U");
    const int n = int(H / dx);
    water.append(std::size_t(n * n));
    for (int k = 0; k < n * n; ++k)
    {
        water.position()[std::size_t(k)] = Vector2((k % n + 0.5) * dx, (k / n + 0.5) * dx);
        m[std::size_t(k)] = rho * dx * dx;
        p[std::size_t(k)] = rho * g * (H - water.position()[std::size_t(k)].y());
    }
    ParticleSet<2> grains("grains", ParticleKind::grain);
    grains.addField<scalar>("d", d);
    grains.addField<Vector2>("U");
    grains.append(1);
    grains.position()[0] = Vector2(0.031, 0.029);
    const auto drag = DragModel::New(Dictionary::parse("dragModel Stokes;", "constant/couplingProperties"), nullptr, rho, 1e-6);
    GrainLoads<2> fromPressure, fromArchimedes;
    GrainFluidExchange<2>(3 * d, *drag, rho).interpolate(water, grains, fromPressure);
    GrainFluidExchange<2>(3 * d, *drag, rho, {false, true, Vector2(0, -g)}).interpolate(water, grains, fromArchimedes);
    EXPECT_LT((fromPressure.force[0] - fromArchimedes.force[0]).norm(), 1e-9 * fromArchimedes.force[0].norm());
}
