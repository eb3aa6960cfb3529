// Dictionary syntax, expansion, typed access and the errors users see.

#include "dictionary/DictionaryParser.H"
#include "error/FatalError.H"
#include "fileOps/fileOps.H"
#include "testHelpers.H"

#include <gtest/gtest.h>

#include <fstream>

using namespace sphdem;
using sphdem::test::errorOf;
namespace fs = std::filesystem;

namespace
{

Dictionary parse(const std::string& text) { return Dictionary::parse(text, "test.dict"); }

void writeText(const fs::path& file, const std::string& text)
{
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
}

}  // namespace

TEST(Dictionary, primitivesCommentsAndNesting)
{
    const Dictionary d = parse(R"d(
        FoamFile { version 2.0; format ascii; class dictionary; object test; }
        // line comment
        nu              1e-06;   /* block
                                    comment */
        n               42;
        name            "quoted string";
        model           Ergun;
        on1 yes; on2 on; on3 true; off1 no; off2 off; off3 false;
        g               (0 -9.81 0);
        nuOld           nu [0 2 -1 0 0 0 0] 1.5e-6;
        dims            [0 2 -1 0 0 0 0] 2.5;
        div(phi,U)      Gauss linear;
        outer { inner { value 3.5; } }
    )d");
    EXPECT_DOUBLE_EQ(d.get<double>("nu"), 1e-6);
    EXPECT_EQ(d.get<label>("n"), 42);
    EXPECT_EQ(d.get<std::string>("name"), "quoted string");
    EXPECT_EQ(d.get<std::string>("model"), "Ergun");
    for (const char* k : {"on1", "on2", "on3"}) EXPECT_TRUE(d.get<bool>(k)) << k;
    for (const char* k : {"off1", "off2", "off3"}) EXPECT_FALSE(d.get<bool>(k)) << k;
    EXPECT_EQ(d.get<Vector3>("g"), Vector3(0, -9.81, 0));
    EXPECT_DOUBLE_EQ(d.get<double>("nuOld"), 1.5e-6);
    EXPECT_DOUBLE_EQ(d.get<double>("dims"), 2.5);
    EXPECT_TRUE(d.found("div(phi,U)"));
    EXPECT_DOUBLE_EQ(d.subDict("outer").subDict("inner").get<double>("value"), 3.5);
    EXPECT_EQ(d.subDict("outer").subDict("inner").scopedName(), "outer.inner");
}

TEST(Dictionary, lists)
{
    const Dictionary d = parse(R"d(
        plain (1 2 3);
        sized 3(4 5 6);
        uniform 4{7.5};
        nested ((1 2) (3 4));
        vectors 2((0 0 1) (1 0 0));
        empty ();
    )d");
    EXPECT_EQ(d.get<std::vector<label>>("plain"), (std::vector<label>{1, 2, 3}));
    EXPECT_EQ(d.get<std::vector<label>>("sized"), (std::vector<label>{4, 5, 6}));
    EXPECT_EQ(d.get<std::vector<double>>("uniform"), (std::vector<double>(4, 7.5)));
    const auto nested = d.get<std::vector<std::vector<label>>>("nested");
    ASSERT_EQ(nested.size(), 2u);
    EXPECT_EQ(nested[1], (std::vector<label>{3, 4}));
    const auto vectors = d.get<std::vector<Vector3>>("vectors");
    EXPECT_EQ(vectors[1], Vector3(1, 0, 0));
    EXPECT_TRUE(d.get<std::vector<double>>("empty").empty());
    EXPECT_NE(errorOf([&] { parse("bad 3(1 2);").get<std::vector<label>>("bad"); }).find("announced 3 elements"),
              std::string::npos);
}

TEST(Dictionary, variableExpansion)
{
    const Dictionary d = parse(R"d(
        a 1.5;
        vec (1 2 3);
        sub { b 2; deeper { c 3; up $..b; top $:a; slashUp $../b; } };
        copyA $a;
        braced ${a};
        scoped $sub.b;
        scopedDeep $sub.deeper.c;
        slash $sub/deeper/c;
        list ($a $a);
        dictCopy $sub;
        merged { $sub; extra 4; b 5; }
    )d");
    EXPECT_DOUBLE_EQ(d.get<double>("copyA"), 1.5);
    EXPECT_DOUBLE_EQ(d.get<double>("braced"), 1.5);
    EXPECT_EQ(d.get<label>("scoped"), 2);
    EXPECT_EQ(d.get<label>("scopedDeep"), 3);
    EXPECT_EQ(d.get<label>("slash"), 3);
    const Dictionary& deeper = d.subDict("sub").subDict("deeper");
    EXPECT_EQ(deeper.get<label>("up"), 2);
    EXPECT_DOUBLE_EQ(deeper.get<double>("top"), 1.5);
    EXPECT_EQ(deeper.get<label>("slashUp"), 2);
    EXPECT_EQ(d.get<std::vector<double>>("list"), (std::vector<double>{1.5, 1.5}));
    EXPECT_EQ(d.subDict("dictCopy").subDict("deeper").get<label>("c"), 3);
    // "$sub;" in keyword position merges; a later "b 5;" replaces the merged b in place.
    const Dictionary& merged = d.subDict("merged");
    EXPECT_EQ(merged.get<label>("b"), 5);
    EXPECT_EQ(merged.get<label>("extra"), 4);
    EXPECT_EQ(merged.keys().front(), "b");
}

TEST(Dictionary, variablesAreExpandedWhenRead)
{
    // As in OpenFOAM, $a takes the value a has at that point of the file.
    const Dictionary d = parse("a 1; b $a; a 2;");
    EXPECT_EQ(d.get<label>("b"), 1);
    EXPECT_EQ(d.get<label>("a"), 2);
}

TEST(Dictionary, patternKeys)
{
    const Dictionary d = parse(R"d(
        internalField uniform 0;
        solvers { "(p|rho)" { tol 1; } "p.*" { tol 2; } U { tol 3; } pFinal { $p; relTol 0; } }
        boundary { ".*" { type wall; } inlet { value $internalField; } }
    )d");
    const Dictionary& s = d.subDict("solvers");
    EXPECT_EQ(s.subDict("U").get<label>("tol"), 3);
    EXPECT_EQ(s.subDict("rho").get<label>("tol"), 1);
    // The last matching pattern wins, as in OpenFOAM.
    EXPECT_EQ(s.subDict("p").get<label>("tol"), 2);
    EXPECT_EQ(s.subDict("pFinal").get<label>("tol"), 2);
    // A value's $variable does not match patterns: internalField is not the ".*" dictionary.
    EXPECT_EQ(joinTokens(d.subDict("boundary").subDict("inlet").find("value")->tokens()), "uniform 0");
}

TEST(Dictionary, duplicatesMergeAndRemove)
{
    const Dictionary d = parse(R"d(
        a { x 1; y 2; } b 1; a { y 3; z 4; } b 2;
        c 1; d 2; e 3; f 4;
        #remove c
        #remove (d "e|f")
    )d");
    const Dictionary& a = d.subDict("a");
    EXPECT_EQ(a.get<label>("x"), 1);
    EXPECT_EQ(a.get<label>("y"), 3);
    EXPECT_EQ(a.get<label>("z"), 4);
    EXPECT_EQ(d.get<label>("b"), 2);
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "b"}));
    const Dictionary o = parse("a { x 1; } #inputMode overwrite\n a { y 2; }");
    EXPECT_FALSE(o.subDict("a").found("x"));
}

TEST(Dictionary, includes)
{
    const fs::path dir = sphdem::test::scratchDirectory("include");
    writeText(dir / "system" / "common", "shared 7; nested { deep 8; }\n");
    writeText(dir / "system" / "main", "#include \"common\"\n#includeIfPresent \"absent\"\n"
                                       "#include \"$FOAM_CASE/system/common\"\nvalue $shared;\n");
    const Dictionary d = Dictionary::read(dir / "system" / "main");
    EXPECT_EQ(d.get<label>("value"), 7);
    EXPECT_EQ(d.subDict("nested").get<label>("deep"), 8);
    writeText(dir / "system" / "broken", "#include \"missing\"\n");
    const std::string e = errorOf([&] { Dictionary::read(dir / "system" / "broken"); });
    EXPECT_NE(e.find("broken:1:"), std::string::npos) << e;
    EXPECT_NE(e.find("missing' not found"), std::string::npos) << e;
    writeText(dir / "system" / "self", "#include \"self\"\n");
    EXPECT_NE(errorOf([&] { Dictionary::read(dir / "system" / "self"); }).find("includes itself"), std::string::npos);
    fs::remove_all(dir);
}

TEST(Dictionary, unsupportedDirectivesNameFileAndLine)
{
    for (const char* directive : {"#calc \"1+2\"", "#codeStream { code #{ #}; }", "#includeFunc streamlines", "#eval"})
    {
        const std::string e = errorOf([&] { parse(std::string("a 1;\nb 2;\n") + directive + "\n"); });
        EXPECT_NE(e.find("test.dict:3:"), std::string::npos) << e;
        EXPECT_NE(e.find("is not supported"), std::string::npos) << e;
    }
    const std::string inValue = errorOf([&] { parse("a #calc \"1+2\";"); });
    EXPECT_NE(inValue.find("is not supported"), std::string::npos) << inValue;
}

TEST(Dictionary, syntaxErrorsNameFileLineAndExpectation)
{
    struct Case
    {
        const char* text;
        const char* expected;
    };
    const Case cases[] = {
        {"a 1;\nb 2\n", "test.dict:2: entry 'b' is not terminated by ';'"},
        {"a 1;\nsub {\n x 1;\n", "test.dict:2: dictionary 'sub' opened here is not closed by '}'"},
        {"a (1 2;\n", "not terminated by ';' (unclosed '(')"},
        {"a 1 2);\n", "test.dict:1: unbalanced ')' in entry 'a'"},
        {"a 1;\n}\n", "test.dict:2: unexpected '}'"},
        {"a \"open;\n", "test.dict:1: string is not closed"},
        {"/* open\na 1;\n", "test.dict:1: comment '/*' is not closed"},
        {"a 1.2.3;\n", "test.dict:1: '1.2.3' is not a valid number"},
        {"a $nope;\n", "test.dict:1: variable $nope is not defined"},
        {"(1 2);\n", "test.dict:1: expected a keyword, found '('"},
    };
    for (const Case& c : cases)
    {
        const std::string e = errorOf([&] { parse(c.text); });
        EXPECT_NE(e.find(c.expected), std::string::npos) << "input: " << c.text << "\nerror: " << e;
    }
}

TEST(Dictionary, typedAccessErrors)
{
    const Dictionary d = parse("\n\nsolvers { p { tolerance small; maxIter 1.5; } }\nsolver PCG;\nratio -1;\n");
    const Dictionary& p = d.subDict("solvers").subDict("p");
    std::string e = errorOf([&] { p.get<double>("tolerance"); });
    EXPECT_NE(e.find("test.dict:3: entry 'solvers.p.tolerance': expected a number, found word 'small'"), std::string::npos) << e;
    e = errorOf([&] { p.get<label>("maxIter"); });
    EXPECT_NE(e.find("expected an integer"), std::string::npos) << e;
    e = errorOf([&] { d.get<std::string>("solverz"); });
    EXPECT_NE(e.find("entry 'solverz' is missing (found 'solver"), std::string::npos) << e;
    e = errorOf([&] { d.getChecked<double>("ratio", [](double v) { return v > 0; }, "a value > 0"); });
    EXPECT_NE(e.find("test.dict:5: entry 'ratio': expected a value > 0, found -1"), std::string::npos) << e;
    e = errorOf([&] { d.subDict("solver"); });
    EXPECT_NE(e.find("expected a sub-dictionary"), std::string::npos) << e;
}

TEST(Dictionary, writeAndReadBackIsIdentical)
{
    const std::string text = R"d(FoamFile { version 2.0; format ascii; class dictionary; object t; }
        a 1.25e-07; b "str ing"; c (0 (1 2) 3{4}); d { e yes; "f.*" 2; }
        g            nonuniform List<scalar> 2(0.1 0.2);)d";
    const Dictionary d = parse(text);
    const Dictionary again = parse(d.toFileText());
    EXPECT_EQ(d.toFileText(), again.toFileText());
    EXPECT_DOUBLE_EQ(again.get<double>("a"), 1.25e-7);
    EXPECT_TRUE(again.subDict("d").find("f.*")->isPattern());
    EXPECT_EQ(again.keys().front(), "FoamFile");
}

TEST(Dictionary, setAddsOrReplacesInPlace)
{
    Dictionary d = parse("a 1; b 2;");
    d.set("a", 3.5);
    d.set("c", std::string("word"));
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "b", "c"}));
    EXPECT_DOUBLE_EQ(d.get<double>("a"), 3.5);
    // Doubles are written so they read back exactly.
    d.set("x", 0.1 + 0.2);
    EXPECT_EQ(parse(d.toFileText()).get<double>("x"), 0.1 + 0.2);
}
