// Run-time selection: models registered by name, built from a dictionary entry; an unknown name
// is refused with the file, the line, a spelling hint and the list of valid names.

#include "runTimeSelection/RunTimeSelection.H"
#include "testHelpers.H"

#include <gtest/gtest.h>

using namespace sphdem;
using sphdem::test::errorOf;

namespace
{

struct DragModel
{
    virtual ~DragModel() = default;
    virtual double coefficient(double porosity) const = 0;
};

struct Constant : DragModel
{
    explicit Constant(double c) : c(c) {}
    double coefficient(double) const override { return c; }
    double c;
};

struct Ergun : DragModel
{
    explicit Ergun(double) {}
    double coefficient(double e) const override { return 150 * (1 - e) * (1 - e) / (e * e * e); }
};

using DragTable = RunTimeSelectionTable<DragModel, double>;
const bool registered = DragTable::add("constant", &DragTable::construct<Constant>)
                     && DragTable::add("Ergun", [](double c) { return std::make_unique<Ergun>(c); });

// A second table of the same base and signature, listed in its own order.
struct Ranked;
using RankedTable = RunTimeSelectionTable<Tagged<Ranked, DragModel>, double>;

}  // namespace

addToRunTimeSelectionTable(RankedTable, "zeta", &RankedTable::construct<Constant>, 0)
addToRunTimeSelectionTable(RankedTable, "beta", &RankedTable::construct<Ergun>, 1)
addToRunTimeSelectionTable(RankedTable, "alpha", &RankedTable::construct<Constant>, 1)

namespace
{

}  // namespace

TEST(RunTimeSelection, buildsTheNamedModel)
{
    ASSERT_TRUE(registered);
    const Dictionary d = Dictionary::parse("drag Ergun;\nother constant;\n", "constant/couplingProperties");
    EXPECT_NEAR(DragTable::New("drag", d, "drag", 0.0)->coefficient(0.4), 150 * 0.36 / 0.064, 1e-12);
    EXPECT_DOUBLE_EQ(DragTable::New("drag", d, "other", 2.5)->coefficient(0.4), 2.5);
    EXPECT_EQ(DragTable::names(), (std::vector<std::string>{"Ergun", "constant"}));
}

TEST(RunTimeSelection, unknownNamesListTheValidOnes)
{
    const Dictionary d = Dictionary::parse("\ndrag ergun;\n", "constant/couplingProperties");
    const std::string e = errorOf([&] { DragTable::New("drag", d, "drag", 0.0); });
    EXPECT_NE(e.find("constant/couplingProperties:2: entry 'drag': Unknown drag type 'ergun' (did you mean 'Ergun'?). "
                     "Valid drag types are: (Ergun constant)"),
              std::string::npos)
        << e;
}

TEST(RunTimeSelection, namedEnumerations)
{
    enum class Mode { a, b };
    const Dictionary d = Dictionary::parse("mode b;\nbad c;\n", "x");
    EXPECT_EQ(selectNamed<Mode>(d, "mode", {{"a", Mode::a}, {"b", Mode::b}}, "mode"), Mode::b);
    EXPECT_EQ(selectNamedOrDefault<Mode>(d, "absent", {{"a", Mode::a}}, "mode", Mode::a), Mode::a);
    const std::string e = errorOf([&] { selectNamed<Mode>(d, "bad", {{"a", Mode::a}, {"b", Mode::b}}, "mode"); });
    EXPECT_NE(e.find("x:2: entry 'bad': Unknown mode type 'c'. Valid mode types are: (a b)"), std::string::npos) << e;
}

TEST(RunTimeSelection, ranksOrderTheListingAndTagsSeparateTables)
{
    EXPECT_EQ(RankedTable::names(), (std::vector<std::string>{"zeta", "alpha", "beta"}));
    const Dictionary d = Dictionary::parse("drag beta;\nbad gamma;\n", "constant/couplingProperties");
    EXPECT_DOUBLE_EQ(RankedTable::NewOrDefault("drag", d, "absent", "zeta", 3.0)->coefficient(0.4), 3.0);
    EXPECT_NEAR(RankedTable::NewOrDefault("drag", d, "drag", "zeta", 3.0)->coefficient(0.4), 150 * 0.36 / 0.064, 1e-12);
    const std::string e = errorOf([&] { RankedTable::NewOrDefault("drag", d, "bad", "zeta", 0.0); });
    EXPECT_NE(e.find("constant/couplingProperties:2: entry 'bad': Unknown drag type 'gamma'"), std::string::npos) << e;
    EXPECT_NE(e.find("Valid drag types are: (zeta alpha beta)"), std::string::npos) << e;
    EXPECT_EQ(DragTable::names(), (std::vector<std::string>{"Ergun", "constant"}));
}
