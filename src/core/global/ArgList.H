#pragma once
// Command-line handling shared by every program: -case DIR, -help, -version, -noFunctionObjects
// and the program's own options. Unknown options are errors that list the valid ones.

#include <filesystem>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace sphdem
{

class ArgList
{
public:
    ArgList(std::string program, std::string synopsis);

    // An option with a value (-time 0.5) or a switch (-latestTime), shown under `group` in -help.
    void addOption(const std::string& name, const std::string& valueName, const std::string& description,
                   const std::string& group = "Options");
    void addBoolOption(const std::string& name, const std::string& description,
                       const std::string& group = "Options");
    // A required positional argument.
    void addArgument(const std::string& name, const std::string& description);
    // Extra text printed at the end of -help (examples, notes).
    void addNote(const std::string& note) { notes_.push_back(note); }

    // Returns false when the program should exit 0 (after -help or -version); throws FatalError on
    // bad usage.
    bool parse(int argc, char** argv);

    bool found(const std::string& option) const { return values_.count(option) > 0; }
    const std::string& option(const std::string& name) const;
    double optionScalar(const std::string& name) const;
    const std::string& argument(std::size_t i) const { return arguments_.at(i); }
    std::size_t nArguments() const { return arguments_.size(); }

    const std::filesystem::path& caseDir() const { return caseDir_; }
    // -dict <file>, as OpenFOAM's: a relative path is taken from the case directory; without the
    // option, the case's `standard` (e.g. system/createParticlesDict). addDictOption declares it.
    void addDictOption(const std::string& standard);
    std::filesystem::path dictPath() const;
    bool functionObjects() const { return !found("noFunctionObjects"); }
    const std::string& commandLine() const { return commandLine_; }

    void printUsage(std::ostream& os) const;
    // OpenFOAM-like header: build, exec, date, host, PID, case, threads.
    // `processes`: of a run in parallel (OpenFOAM's nProcs).
    void printBanner(std::ostream& os, int processes = 1) const;

private:
    struct Option
    {
        std::string name, valueName, description, group;
    };
    const Option* findOption(const std::string& name) const;

    std::string program_, synopsis_, commandLine_;
    std::vector<Option> options_;
    std::vector<std::pair<std::string, std::string>> positional_;
    std::vector<std::string> notes_;
    std::map<std::string, std::string> values_;
    std::vector<std::string> arguments_;
    std::filesystem::path caseDir_ = ".";
    std::string standardDict_;
};

}  // namespace sphdem
