#include "RunTimeSelection.H"

namespace sphdem
{

std::string listNames(const std::vector<std::string>& names)
{
    std::string s = "(";
    for (std::size_t i = 0; i < names.size(); ++i) s += (i ? " " : "") + names[i];
    return s + ")";
}

void unknownSelection(const std::string& kind, const std::string& name, const std::vector<std::string>& valid,
                      const std::string& file, int line, const std::string& context)
{
    const std::string hint = closestMatch(name, valid);
    throw FatalError(file, line,
                     context + ": Unknown " + kind + " type '" + name + "'"
                         + (hint.empty() ? "" : " (did you mean '" + hint + "'?)") + ". Valid " + kind
                         + " types are: " + listNames(valid));
}

}  // namespace sphdem
