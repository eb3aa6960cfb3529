// The drag laws of the coupling against their limits and against each other: the dilute laws go
// to Stokes' drag at Re -> 0; Di Felice's C_D follows the standard drag curve; Gidaspow's dense
// branch is Ergun's law, which the transmissive law with Ergun's closure must give too (two forms
// written independently); the transmissive drag summed over the grains of a volume is the unified
// equation's resistance on its water; the drag grows as the bed gets denser; bad names are refused.

#include "drag/DragModel.H"
#include "testHelpers.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace sphdem;
using namespace sphdem::test;

namespace
{
const double rho = 1000, nu = 1e-6, mu = rho * nu;

std::unique_ptr<DragModel> drag(const std::string& name, const std::string& closure = "Ergun")
{
    const Dictionary coupling = Dictionary::parse("dragModel " + name + ";", "constant/couplingProperties");
    const Dictionary porosity = Dictionary::parse("resistanceModel " + closure + ";", "constant/porosityProperties");
    return DragModel::New(coupling, &porosity, rho, nu);
}
}  // namespace

// At eps = 1 and Re = 1e-6 Wen & Yu's correction 0.15 Re^0.687 is 1e-5 of the drag, so Gidaspow
// must give 3 pi mu d to 1e-4; Di Felice's fit tends to 4.8^2/24 = 0.96 of it (its known
// creeping-flow offset), up to the cross term 2 x 0.63 sqrt(Re) / 4.8 = 2.6e-4 (bound 5e-4).
TEST(DragModels, DiluteLawsTendToStokes)
{
    const double d = 1e-4, s = 1e-6 * nu / d;
    const double stokes = 3 * M_PI * mu * d;
    EXPECT_NEAR(drag("Stokes")->coefficient({1, d, s}) / stokes, 1, 1e-12);
    EXPECT_NEAR(drag("Gidaspow")->coefficient({1, d, s}) / stokes, 1, 1e-4);
    EXPECT_NEAR(drag("DiFelice")->coefficient({1, d, s}) / stokes, 4.8 * 4.8 / 24, 5e-4);
    EXPECT_GT(drag("DiFelice")->coefficient({1, d, 0}), 0) << "finite drag coefficient at zero slip";
    EXPECT_TRUE(std::isfinite(drag("transmissive")->coefficient({1, d, 0.1}))) << "eps = 1 must not divide by zero";
}

// Di Felice's C_D = (0.63 + 4.8/sqrt(Re))^2 (Dallavalle's) is a fit of the standard drag curve of a
// sphere; over 0.1 <= Re <= 100 it stays within 15% of Schiller & Naumann's 24/Re (1 + 0.15 Re^0.687)
// (itself within 5% of the measurements there): 1%, 7%, 11%, 13% at Re = 0.1, 1, 10, 100. Above,
// the fit drifts high (27% at Re = 500, 39% at 1000: a known property of the law, not tested).
TEST(DragModels, DiFeliceFollowsTheStandardDragCurve)
{
    const auto model = drag("DiFelice");
    const double d = 1e-3;
    for (double Re : {0.1, 1.0, 10.0, 100.0})
    {
        const double s = Re * nu / d;
        const double cd = model->coefficient({1, d, s}) * s / (0.5 * rho * M_PI / 4 * d * d * s * s);
        const double standard = 24 / Re * (1 + 0.15 * std::pow(Re, 0.687));
        EXPECT_NEAR(cd / standard, 1, 0.15) << "Re " << Re << ": C_D " << cd << " against " << standard;
    }
}

// Gidaspow below eps = 0.8 is Ergun per unit mixture volume, 150 (1-eps)^2 mu/(eps d^2) +
// 1.75 (1-eps) rho |s|/d, over the (1-eps)/V_s grains in it; the transmissive law with Ergun's
// closure is eps rho (a + b eps|s|) eps V_s/(1-eps) with a, b per unit water mass. The same law.
TEST(DragModels, GidaspowDenseBranchIsTheTransmissiveErgunDrag)
{
    const auto gidaspow = drag("Gidaspow"), transmissive = drag("transmissive", "Ergun");
    for (double eps : {0.35, 0.5, 0.8})
        for (double s : {1e-4, 1e-2, 1.0})
        {
            const DragInput in{eps, 2.7e-3, s};
            EXPECT_NEAR(gidaspow->coefficient(in) / transmissive->coefficient(in), 1, 1e-12) << eps << " " << s;
        }
    // Above 0.8 Wen & Yu takes over (Gidaspow's switch is discontinuous, as published).
    EXPECT_GT(std::abs(gidaspow->coefficient({0.81, 2.7e-3, 0.01}) / transmissive->coefficient({0.81, 2.7e-3, 0.01}) - 1), 0.01);
}

// The water in a volume V of bed feels the resistance eps rho (a + b |u_r|) u_r V (the unified
// equation per unit water mass times the water's mass); its grains, (1 - eps) V / V_s of them,
// must carry exactly the opposite force for momentum to balance. For every closure and grain size
// (the drag is built from porosity factors at d = 1 and the closures' d-scaling), to round-off.
TEST(DragModels, TransmissiveDragSumsToTheWatersResistance)
{
    for (const std::string name : {"Ergun", "vanGent", "Engelund", "Jensen2014"})
    {
        const Dictionary porosity = Dictionary::parse("resistanceModel " + name + ";", "constant/porosityProperties");
        const auto closure = ResistanceModel::New(porosity);
        const auto model = drag("transmissive", name);
        for (double d : {2e-4, 2.7e-3, 0.0159})
            for (double eps : {0.3, 0.49, 0.7})
            {
                const double Vs = M_PI / 6 * d * d * d, slip = 0.05, ur = eps * slip;
                const ResistanceCoefficients r = closure->coefficients(eps, d, nu);
                const double onWater = eps * rho * (r.a + r.b * ur) * ur;  // per unit volume
                const double onGrains = (1 - eps) / Vs * model->coefficient({eps, d, slip}) * slip;
                EXPECT_NEAR(onGrains / onWater, 1, 1e-12) << name << " d " << d << " eps " << eps;
            }
    }
}

// Denser beds hold their grains harder: at a fixed slip every law's coefficient grows as eps falls
// (the basis of hindered settling).
TEST(DragModels, DragGrowsAsTheBedGetsDenser)
{
    for (const std::string name : {"DiFelice", "Gidaspow", "transmissive"})
    {
        const auto model = drag(name);
        double previous = 0;
        for (double eps = 0.99; eps > 0.35; eps -= 0.04)
        {
            const double beta = model->coefficient({eps, 1e-3, 0.01});
            EXPECT_GT(beta, previous) << name << " at eps " << eps;
            previous = beta;
        }
    }
}

TEST(DragModels, BadNamesAndMissingClosureAreRefused)
{
    const Dictionary coupling = Dictionary::parse("dragModel diFelice;", "constant/couplingProperties");
    const std::string unknown = errorOf([&] { DragModel::New(coupling, nullptr, rho, nu); });
    EXPECT_NE(unknown.find("constant/couplingProperties"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("(DiFelice Gidaspow Stokes transmissive)"), std::string::npos) << unknown;
    const Dictionary transmissive = Dictionary::parse("dragModel transmissive;", "constant/couplingProperties");
    const std::string missing = errorOf([&] { DragModel::New(transmissive, nullptr, rho, nu); });
    EXPECT_NE(missing.find("constant/porosityProperties"), std::string::npos) << missing;
}

// Every law adds itself to the table from its own file; the transmissive law, the only one that
// needs a porous closure, offers the others from that table when the case has none.
TEST(DragModels, LawsAreTheRegisteredTable)
{
    EXPECT_EQ(DragModel::Table::names(), (std::vector<std::string>{"DiFelice", "Gidaspow", "Stokes", "transmissive"}));
    EXPECT_EQ(DragModel::names(), DragModel::Table::names());
    for (const std::string& name : DragModel::Table::names()) EXPECT_EQ(drag(name)->name(), name);
    const Dictionary coupling = Dictionary::parse("dragModel stokes;", "constant/couplingProperties");
    const std::string unknown = errorOf([&] { DragModel::New(coupling, nullptr, rho, nu); });
    EXPECT_NE(unknown.find("(did you mean 'Stokes'?). Valid dragModel types are: " + listNames(DragModel::Table::names())),
              std::string::npos) << unknown;
    const Dictionary transmissive = Dictionary::parse("dragModel transmissive;", "constant/couplingProperties");
    const std::string missing = errorOf([&] { DragModel::New(transmissive, nullptr, rho, nu); });
    EXPECT_NE(missing.find("or choose (DiFelice Gidaspow Stokes)"), std::string::npos) << missing;
}
