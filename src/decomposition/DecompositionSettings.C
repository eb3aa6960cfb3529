#include "DecompositionSettings.H"
#include "error/FatalError.H"

#include <algorithm>

namespace sphdem
{

DecompositionSettings DecompositionSettings::read(const std::filesystem::path& dictFile)
{
    if (!std::filesystem::exists(dictFile))
        throw FatalError(dictFile.string(), 0, "not found: it says how to decompose the case (numberOfSubdomains, method)");
    const Dictionary dict = Dictionary::read(dictFile);
    const std::vector<std::string> methods = DecompositionMethod::Table::names();
    std::vector<std::string> known{"FoamFile", "numberOfSubdomains", "method", "imbalanceTolerance", "maxImbalance", "weights"};
    for (const std::string& m : methods) known.push_back(m + "Coeffs");
    dict.refuseMisspeltKeys(known);

    DecompositionSettings s;
    s.file = dictFile;
    s.subdomains = int(dict.getChecked<label>("numberOfSubdomains", [](label n) { return n >= 1 && n <= 1 << 20; },
                                              "a number of subdomains from 1 to 1048576"));
    s.methodName = dict.get<std::string>("method");
    const std::string coeffsName = s.methodName + "Coeffs";
    const Dictionary empty(coeffsName, dict.file(), &dict);
    const Dictionary* coeffs = dict.findDict(coeffsName);
    s.method = DecompositionMethod::Table::New("decomposition method", dict, "method", coeffs ? *coeffs : empty);
    s.imbalanceTolerance = dict.getCheckedOrDefault<double>("imbalanceTolerance", s.imbalanceTolerance, [](double t) { return t >= 1; },
                                                            "a ratio of largest to mean subdomain weight >= 1");
    s.maxImbalance = dict.getCheckedOrDefault<double>("maxImbalance", s.maxImbalance, [](double t) { return t >= 0; },
                                                      "a fraction >= 0 by which the busiest process's work may exceed the mean");
    if (const Dictionary* w = dict.findDict("weights"))
    {
        for (const std::string& set : w->keys())
        {
            s.weights[set] = w->getChecked<double>(set, [](double v) { return v > 0; }, "a relative work per particle > 0");
            s.weightLines[set] = w->find(set)->line;
        }
    }
    return s;
}

double DecompositionSettings::weight(const std::string& set, ParticleKind kind) const
{
    const auto it = weights.find(set);
    if (it != weights.end()) return it->second;
    return kind == ParticleKind::wall ? 0.1 : 1.0;
}

void DecompositionSettings::checkWeights(const std::vector<std::string>& setNames, const std::string& timeDir) const
{
    std::string list;
    for (const std::string& n : setNames) list += (list.empty() ? "" : " ") + n;
    for (const auto& [set, w] : weights)
        if (std::find(setNames.begin(), setNames.end(), set) == setNames.end())
            throw FatalError(file.string(), weightLines.at(set),
                             "entry 'weights." + set + "': " + timeDir + " has no particle set '" + set + "' (its sets: (" + list + "))");
}

}  // namespace sphdem
