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
const bool registered = DragTable::add("constant", [](double c) { return std::make_unique<Constant>(c); })
                     && DragTable::add("Ergun", [](double c) { return std::make_unique<Ergun>(c); });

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
