// Reads every dictionary of OpenFOAM's tutorials (Debian package openfoam-examples) with our
// parser and with OpenFOAM's `foamDictionary -expand`, and compares the two token by token.
// Files that use a directive we do not support must be refused with "not supported"; of the
// others at least 95% must agree (the issue's bar). Disagreements are listed in the report file
// and each must fall under a documented limitation (see doc/dictionaries.md).

#include "dictionary/DictionaryParser.H"
#include "error/FatalError.H"
#include "fileOps/fileOps.H"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <thread>

using namespace sphdem;
namespace fs = std::filesystem;

namespace
{

const fs::path examples = "/usr/share/doc/openfoam-examples/examples";

bool run(const std::string& command, std::string& output)
{
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return false;
    char buffer[65536];
    std::size_t n;
    while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) output.append(buffer, n);
    return pclose(pipe) == 0;
}

bool sameToken(const Token& a, const Token& b)
{
    if (a.isNumber() && b.isNumber())
    {
        // foamDictionary writes 6 significant digits: agree to that precision.
        const double x = a.number(), y = b.number();
        return std::abs(x - y) <= 5e-6 * std::max(std::abs(x), std::abs(y)) + 1e-300;
    }
    if (a.type != b.type) return false;
    if (a.type == Token::Type::Punctuation) return a.punctuation == b.punctuation;
    return a.text == b.text;
}

// Empty string when equal, else where they first differ.
std::string compare(const Dictionary& ours, const Dictionary& theirs, const std::string& scope)
{
    const auto& a = ours.entries();
    const auto& b = theirs.entries();
    for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i)
    {
        if (i >= a.size()) return scope + ": foamDictionary has extra entry '" + b[i].keyword() + "'";
        if (i >= b.size()) return scope + ": we have extra entry '" + a[i].keyword() + "'";
        const Entry& x = a[i];
        const Entry& y = b[i];
        const std::string here = scope + "/" + x.keyword();
        if (x.keyword() != y.keyword()) return here + ": keyword differs from '" + y.keyword() + "'";
        if (x.isDict() != y.isDict()) return here + ": dictionary versus value";
        if (x.isDict())
        {
            const std::string d = compare(x.dict(), y.dict(), here);
            if (!d.empty()) return d;
            continue;
        }
        const TokenList& s = x.tokens();
        const TokenList& t = y.tokens();
        if (s.size() != t.size())
            return here + ": " + std::to_string(s.size()) + " tokens versus " + std::to_string(t.size()) + " ("
                 + joinTokens(s).substr(0, 80) + " | " + joinTokens(t).substr(0, 80) + ")";
        for (std::size_t k = 0; k < s.size(); ++k)
            if (!sameToken(s[k], t[k]))
                return here + ": token " + std::to_string(k) + " " + s[k].describe() + " versus " + t[k].describe();
    }
    return "";
}

// The documented reasons why a dictionary that foamDictionary reads is not read the same here
// (doc/dictionaries.md, "Differences from foamDictionary"); anything else is a bug.
std::string knownDifference(const std::string& outcome)
{
    if (outcome.find("not found") != std::string::npos && outcome.find("#include") != std::string::npos)
        return "missing #include file is an error here (OpenFOAM warns and continues)";
    if (outcome.find("variable $") != std::string::npos && outcome.find("is not defined") != std::string::npos)
    {
        const auto p = outcome.find("variable $") + 10;
        if (outcome.find('$', p) < outcome.find(' ', p)) return "variable inside a variable name ($:$name, $_${name})";
        return "undefined variable is an error here (OpenFOAM warns and continues)";
    }
    if (outcome.find("expected a keyword, found integer") != std::string::npos
        || outcome.find("expected a keyword, found '('") != std::string::npos)
        return "a bare list at top level (polyMesh/boundary, sets, cloud positions) is not a dictionary";
    if (outcome.find("expected a keyword, found '{'") != std::string::npos)
        return "stray braces at top level";
    return "";
}

}  // namespace

TEST(FoamDictionaryAgreement, openfoamExamples)
{
    if (!fs::is_directory(examples) || std::system("command -v foamDictionary > /dev/null 2>&1") != 0)
        GTEST_SKIP() << "needs Debian packages openfoam and openfoam-examples";
    setenv("WM_PROJECT_DIR", "/usr/share/openfoam", 0);

    std::vector<fs::path> files;
    for (const auto& item : fs::recursive_directory_iterator(examples))
    {
        if (!item.is_regular_file() || item.path().extension() == ".gz") continue;
        std::ifstream in(item.path());
        std::string line;
        bool header = false;
        for (int i = 0; i < 20 && std::getline(in, line); ++i)
            if (line.rfind("FoamFile", 0) == 0) header = true;
        if (header) files.push_back(item.path());
    }
    std::sort(files.begin(), files.end());
    ASSERT_GT(files.size(), 1000u) << "openfoam-examples looks incomplete";

    std::atomic<std::size_t> next{0};
    std::mutex mutex;
    std::size_t agree = 0, unsupported = 0, foamFailed = 0;
    std::vector<std::string> disagreements;
    std::map<std::string, int> unsupportedDirectives;
    const auto worker = [&] {
        for (std::size_t i = next++; i < files.size(); i = next++)
        {
            const fs::path& file = files[i];
            std::string outcome;
            bool isUnsupported = false;
            Dictionary ours;
            try
            {
                DictionaryParser parser;
                parser.setCaseDirectory(file.parent_path().parent_path());
                ours = parser.parseFile(file);
            }
            catch (const FatalError& e)
            {
                outcome = e.what();
                isUnsupported = outcome.find("is not supported") != std::string::npos;
                if (!isUnsupported) outcome = "our parser failed: " + outcome;
            }
            std::string text;
            const bool foamOk = run("cd '" + file.parent_path().parent_path().string()
                                        + "' && foamDictionary -expand '" + file.string() + "' 2>/dev/null",
                                    text);
            std::lock_guard<std::mutex> lock(mutex);
            if (isUnsupported)
            {
                ++unsupported;
                const auto p = outcome.find("directive '#");
                unsupportedDirectives[p == std::string::npos ? outcome : outcome.substr(p + 11, outcome.find('\'', p + 12) - p - 11)]++;
                continue;
            }
            if (!foamOk)
            {
                ++foamFailed;
                continue;
            }
            if (outcome.empty())
            {
                try
                {
                    const Dictionary theirs = Dictionary::parse(text, "foamDictionary output");
                    outcome = compare(ours, theirs, "");
                }
                catch (const FatalError& e)
                {
                    outcome = std::string("cannot read foamDictionary's output: ") + e.what();
                }
            }
            if (outcome.empty()) ++agree;
            else disagreements.push_back(fs::relative(file, examples).string() + ": " + outcome);
        }
    };
    std::thread a(worker), b(worker);
    a.join();
    b.join();

    const std::size_t comparable = agree + disagreements.size();
    std::ofstream report("foamDictionaryAgreement.txt");
    report << "files " << files.size() << "\nagree " << agree << " of " << comparable << " comparable\n"
           << "refused as unsupported " << unsupported << "\nfoamDictionary itself failed " << foamFailed << '\n';
    for (const auto& [d, n] : unsupportedDirectives) report << "  unsupported " << d << ": " << n << '\n';
    std::sort(disagreements.begin(), disagreements.end());
    std::map<std::string, int> reasons;
    std::vector<std::string> unexplained;
    for (const std::string& d : disagreements)
    {
        const std::string reason = knownDifference(d);
        report << "DISAGREE " << d << "\n    reason: " << (reason.empty() ? "UNEXPLAINED" : reason) << '\n';
        if (reason.empty()) unexplained.push_back(d);
        else reasons[reason]++;
    }
    std::cout << "[ agreement ] " << agree << " of " << comparable << " comparable dictionaries agree with foamDictionary -expand ("
              << unsupported << " refused as unsupported, " << foamFailed << " that foamDictionary cannot read); details in "
              << fs::absolute("foamDictionaryAgreement.txt").string() << '\n';
    for (const auto& [reason, n] : reasons) std::cout << "  " << n << " x " << reason << '\n';
    // The issue's acceptance bar.
    EXPECT_GE(double(agree), 0.95 * double(comparable));
    // Every disagreement must be one of the documented differences.
    for (const std::string& d : unexplained) ADD_FAILURE() << "unexplained disagreement: " << d;
}
