#pragma once
// Run-time selection of models by name, in the manner of OpenFOAM: an unknown name stops with
// "Unknown <kind> type 'x' ... Valid <kind> types are: (a b c)", naming the file and entry.
// Models register a factory; the selected model is then used through templates or a virtual
// interface above the particle loops, never inside a pair loop.

#include "dictionary/Dictionary.H"
#include "error/FatalError.H"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace sphdem
{

// "(a b c)" for messages.
std::string listNames(const std::vector<std::string>& names);

// The error for a name that is not in `valid`.
[[noreturn]] void unknownSelection(const std::string& kind, const std::string& name,
                                   const std::vector<std::string>& valid, const std::string& file, int line,
                                   const std::string& context);

template<class Base, class... Args>
class RunTimeSelectionTable
{
public:
    using Factory = std::function<std::unique_ptr<Base>(Args...)>;

    // Called once per model, typically from a static registrar in the model's source file.
    static bool add(const std::string& name, Factory factory)
    {
        table().emplace(name, std::move(factory));
        return true;
    }

    static std::vector<std::string> names()
    {
        std::vector<std::string> n;
        for (const auto& item : table()) n.push_back(item.first);
        return n;
    }

    // Reads the model name from `dict.key` and builds it.
    static std::unique_ptr<Base> New(const std::string& kind, const Dictionary& dict, const std::string& key,
                                     Args... args)
    {
        const std::string name = dict.get<std::string>(key);
        const auto it = table().find(name);
        if (it == table().end())
        {
            const Entry* e = dict.find(key);
            unknownSelection(kind, name, names(), e->file, e->line, dict.where(key));
        }
        return it->second(std::forward<Args>(args)...);
    }

private:
    static std::map<std::string, Factory>& table()
    {
        static std::map<std::string, Factory> t;
        return t;
    }
};

// A word entry restricted to a fixed set of names mapped to values (enumerations such as
// writeControl); the error lists the valid names.
template<class E>
E selectNamed(const Dictionary& dict, const std::string& key, const std::vector<std::pair<std::string, E>>& valid,
              const std::string& kind)
{
    const std::string name = dict.get<std::string>(key);
    std::vector<std::string> names;
    for (const auto& [n, value] : valid)
    {
        if (n == name) return value;
        names.push_back(n);
    }
    const Entry* e = dict.find(key);
    unknownSelection(kind, name, names, e->file, e->line, dict.where(key));
}

template<class E>
E selectNamedOrDefault(const Dictionary& dict, const std::string& key,
                       const std::vector<std::pair<std::string, E>>& valid, const std::string& kind, E value)
{
    return dict.found(key) ? selectNamed(dict, key, valid, kind) : value;
}

}  // namespace sphdem
