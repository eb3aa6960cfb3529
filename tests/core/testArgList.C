// Command-line handling common to every program.

#include "error/FatalError.H"
#include "global/ArgList.H"
#include "version.H"

#include <gtest/gtest.h>

#include <sstream>

using namespace sphdem;

namespace
{

struct Argv
{
    explicit Argv(std::vector<std::string> a) : args(std::move(a))
    {
        for (auto& s : args) pointers.push_back(s.data());
    }
    int argc() { return int(pointers.size()); }
    char** argv() { return pointers.data(); }
    std::vector<std::string> args;
    std::vector<char*> pointers;
};

ArgList makeArgs()
{
    ArgList a("tool", "A test tool.");
    a.addOption("time", "t", "Time to process");
    a.addBoolOption("latestTime", "Process the latest time only");
    return a;
}

}  // namespace

TEST(ArgList, optionsAndCase)
{
    ArgList a = makeArgs();
    Argv v({"tool", "-case", "/tmp", "-time", "0.5", "-latestTime"});
    ASSERT_TRUE(a.parse(v.argc(), v.argv()));
    EXPECT_EQ(a.caseDir(), "/tmp");
    EXPECT_DOUBLE_EQ(a.optionScalar("time"), 0.5);
    EXPECT_TRUE(a.found("latestTime"));
    EXPECT_TRUE(a.functionObjects());
}

TEST(ArgList, helpListsEveryOptionAndStops)
{
    ArgList a = makeArgs();
    std::ostringstream os;
    a.printUsage(os);
    for (const char* s : {"-case <dir>", "-help", "-noFunctionObjects", "-time <t>", "-latestTime", "A test tool."})
        EXPECT_NE(os.str().find(s), std::string::npos) << s;
    Argv v({"tool", "-help"});
    testing::internal::CaptureStdout();
    EXPECT_FALSE(a.parse(v.argc(), v.argv()));
    testing::internal::GetCapturedStdout();
}

TEST(ArgList, versionNamesTheProgramAndTheReleaseAndStops)
{
    ArgList a = makeArgs();
    Argv v({"tool", "-version"});
    testing::internal::CaptureStdout();
    EXPECT_FALSE(a.parse(v.argc(), v.argv()));
    EXPECT_EQ(testing::internal::GetCapturedStdout(), std::string("tool: sphdem ") + SPHDEM_VERSION + "\n");
}

TEST(ArgList, dictIsTakenFromTheCaseAsOpenFoamDoes)
{
    const auto path = [](std::vector<std::string> argv) {
        ArgList a("tool", "A test tool.");
        a.addDictOption("system/toolDict");
        Argv v(std::move(argv));
        EXPECT_TRUE(a.parse(v.argc(), v.argv()));
        return a.dictPath();
    };
    EXPECT_EQ(path({"tool", "-case", "/tmp"}), std::filesystem::path("/tmp/system/toolDict"));
    EXPECT_EQ(path({"tool", "-case", "/tmp", "-dict", "system/otherDict"}), std::filesystem::path("/tmp/system/otherDict"));
    EXPECT_EQ(path({"tool", "-case", "/tmp", "-dict", "/etc/absoluteDict"}), std::filesystem::path("/etc/absoluteDict"));
}

TEST(ArgList, usageErrors)
{
    const auto error = [](std::vector<std::string> args) {
        ArgList a = makeArgs();
        Argv v(std::move(args));
        try
        {
            a.parse(v.argc(), v.argv());
        }
        catch (const FatalError& e)
        {
            return std::string(e.what());
        }
        return std::string();
    };
    std::string e = error({"tool", "-lastestTime"});
    EXPECT_NE(e.find("unknown option '-lastestTime' (did you mean '-latestTime'?)"), std::string::npos) << e;
    EXPECT_NE(e.find("Valid options are: ("), std::string::npos) << e;
    e = error({"tool", "-time"});
    EXPECT_NE(e.find("option '-time' expects a value <t>"), std::string::npos) << e;
    e = error({"tool", "-case", "/no/such/dir"});
    EXPECT_NE(e.find("-case '/no/such/dir' is not a directory"), std::string::npos) << e;
    e = error({"tool", "stray"});
    EXPECT_NE(e.find("expected 0 argument(s)"), std::string::npos) << e;
}
