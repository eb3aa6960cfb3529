#include "ArgList.H"
#include "error/FatalError.H"
#include "runTimeSelection/RunTimeSelection.H"
#include "version.H"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace sphdem
{

ArgList::ArgList(std::string program, std::string synopsis) : program_(std::move(program)), synopsis_(std::move(synopsis))
{
    // The log is flushed per line, as OpenFOAM's: a run killed or crashed leaves every line it
    // printed (block-buffered into a file it lost its last 4 kB, several steps). std::cout writes
    // through stdout while synchronised with stdio (the default).
    std::setvbuf(stdout, nullptr, _IOLBF, 1 << 16);
    addOption("case", "dir", "Case directory (default: the current directory)", "Standard options");
    addBoolOption("noFunctionObjects", "Do not execute function objects", "Standard options");
    addBoolOption("help", "Print this usage and exit", "Standard options");
    addBoolOption("version", "Print the version of sphdem and exit", "Standard options");
}

void ArgList::addOption(const std::string& name, const std::string& valueName, const std::string& description,
                        const std::string& group)
{
    options_.push_back({name, valueName, description, group});
}

void ArgList::addBoolOption(const std::string& name, const std::string& description, const std::string& group)
{
    options_.push_back({name, "", description, group});
}

void ArgList::addArgument(const std::string& name, const std::string& description)
{
    positional_.emplace_back(name, description);
}

void ArgList::addDictOption(const std::string& standard)
{
    standardDict_ = standard;
    addOption("dict", "file", "Use this dictionary instead of " + standard + " (a relative path is taken from the case)");
}

std::filesystem::path ArgList::dictPath() const
{
    const std::filesystem::path given = found("dict") ? std::filesystem::path(option("dict")) : std::filesystem::path(standardDict_);
    return given.is_absolute() ? given : caseDir_ / given;
}

const ArgList::Option* ArgList::findOption(const std::string& name) const
{
    for (const Option& o : options_)
        if (o.name == name) return &o;
    return nullptr;
}

bool ArgList::parse(int argc, char** argv)
{
    commandLine_ = program_;
    for (int i = 1; i < argc; ++i) commandLine_ += std::string(" ") + argv[i];
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i];
        if (arg.size() > 1 && arg[0] == '-' && !(std::isdigit(static_cast<unsigned char>(arg[1])) || arg[1] == '.'))
        {
            const std::string name = arg.substr(arg[1] == '-' ? 2 : 1);
            const Option* o = findOption(name);
            if (!o)
            {
                std::vector<std::string> names;
                for (const Option& opt : options_) names.push_back("-" + opt.name);
                const std::string hint = closestMatch("-" + name, names);
                throw FatalError(program_ + ": unknown option '" + arg + "'"
                                 + (hint.empty() ? "" : " (did you mean '" + hint + "'?)")
                                 + ". Valid options are: " + listNames(names) + ". See '" + program_ + " -help'.");
            }
            if (o->valueName.empty()) values_[name] = "";
            else
            {
                if (i + 1 >= argc)
                    throw FatalError(program_ + ": option '-" + name + "' expects a value <" + o->valueName + ">");
                values_[name] = argv[++i];
            }
        }
        else arguments_.push_back(arg);
    }
    if (found("help"))
    {
        printUsage(std::cout);
        return false;
    }
    if (found("version"))
    {
        std::cout << program_ << ": sphdem " << SPHDEM_VERSION << '\n';
        return false;
    }
    if (arguments_.size() != positional_.size())
    {
        std::string expected;
        for (const auto& p : positional_) expected += " <" + p.first + ">";
        throw FatalError(program_ + ": expected " + std::to_string(positional_.size()) + " argument(s)"
                         + (expected.empty() ? "" : " (" + expected.substr(1) + ")") + ", found "
                         + std::to_string(arguments_.size()) + ". See '" + program_ + " -help'.");
    }
    if (found("case"))
    {
        caseDir_ = values_["case"];
        if (!std::filesystem::is_directory(caseDir_))
            throw FatalError(program_ + ": -case '" + caseDir_.string() + "' is not a directory");
    }
    return true;
}

const std::string& ArgList::option(const std::string& name) const
{
    const auto it = values_.find(name);
    if (it == values_.end()) throw FatalError(program_ + ": option '-" + name + "' was not given");
    return it->second;
}

double ArgList::optionScalar(const std::string& name) const
{
    const std::string& text = option(name);
    try
    {
        std::size_t used = 0;
        const double value = std::stod(text, &used);
        if (used == text.size()) return value;
    }
    catch (const std::exception&)
    {
    }
    throw FatalError(program_ + ": option '-" + name + "' expects a number, found '" + text + "'");
}

void ArgList::printUsage(std::ostream& os) const
{
    os << "\nUsage: " << program_ << " [OPTIONS]";
    for (const auto& p : positional_) os << " <" << p.first << '>';
    os << "\n\n" << synopsis_ << "\n";
    if (!positional_.empty())
    {
        os << "\nArguments\n";
        for (const auto& [name, description] : positional_)
            os << "  " << std::left << std::setw(26) << ("<" + name + ">") << description << '\n';
    }
    std::vector<std::string> groups;
    for (const Option& o : options_)
        if (std::find(groups.begin(), groups.end(), o.group) == groups.end()) groups.push_back(o.group);
    // The program's own options first, the standard ones last.
    std::stable_partition(groups.begin(), groups.end(), [](const std::string& g) { return g != "Standard options"; });
    for (const std::string& g : groups)
    {
        os << '\n' << g << '\n';
        for (const Option& o : options_)
        {
            if (o.group != g) continue;
            const std::string left = "-" + o.name + (o.valueName.empty() ? "" : " <" + o.valueName + ">");
            os << "  " << std::left << std::setw(26) << left << o.description << '\n';
        }
    }
    for (const std::string& n : notes_) os << '\n' << n << '\n';
    os << "\nsphdem " << SPHDEM_VERSION << "\n";
}

void ArgList::printBanner(std::ostream& os, int processes) const
{
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    char host[256] = "unknown";
    gethostname(host, sizeof(host) - 1);
    int threads = 1;
#ifdef _OPENMP
    threads = omp_get_max_threads();
#endif
    os << "/*---------------------------------------------------------------------------*\\\n"
       << "|  sphdem: SPH-DEM solid-liquid flow (stabilized ISPH + DEM)                  |\n"
       << "\\*---------------------------------------------------------------------------*/\n"
       << "Build  : " << SPHDEM_VERSION << '\n'
       << "Exec   : " << commandLine_ << '\n'
       << "Date   : " << std::put_time(std::localtime(&now), "%b %d %Y") << '\n'
       << "Time   : " << std::put_time(std::localtime(&now), "%H:%M:%S") << '\n'
       << "Host   : " << host << '\n'
       << "PID    : " << getpid() << '\n'
       << "Case   : " << std::filesystem::absolute(caseDir_).lexically_normal().string() << '\n'
       << "nProcs : " << processes << " (OpenMP threads: " << threads << (processes > 1 ? " each" : "") << ")\n"
       << "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n";
}

}  // namespace sphdem
