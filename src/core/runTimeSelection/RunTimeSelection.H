#pragma once
// Run-time selection of models by name, in the manner of OpenFOAM: an unknown name stops with
// "Unknown <kind> type 'x' ... Valid <kind> types are: (a b c)", naming the file and entry.
// Models register a factory; the selected model is then used through templates or a virtual
// interface above the particle loops, never inside a pair loop.

#include "dictionary/Dictionary.H"
#include "error/FatalError.H"

#include <algorithm>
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

// Tables are told apart by their type; where one base has several tables of the same signature
// (the preconditioners of each Krylov solver), Base is Tagged<Tag, Product> and the factories
// build a Product. Only ever a template argument, so it needs no definition.
template<class Tag, class Product>
struct Tagged;

template<class Base>
struct SelectionProduct
{
    using type = Base;
};

template<class Tag, class Product>
struct SelectionProduct<Tagged<Tag, Product>>
{
    using type = Product;
};

// The models of one family by name. Each model adds itself from its own source file through
// addToRunTimeSelectionTable, so the list an unknown name is answered with is the list of what
// can be built. A family's header declares its table `extern template class` and one .C of its
// library instantiates it: table() then exists once in the process, in that library, and every
// other library or program that registers or selects reaches that one.
template<class Base, class... Args>
class RunTimeSelectionTable
{
public:
    using Product = typename SelectionProduct<Base>::type;
    using Factory = std::function<std::unique_ptr<Product>(Args...)>;

    // `rank` orders the listing where a family lists its models other than by name (the default
    // first); models of equal rank are listed by name.
    static bool add(const std::string& name, Factory factory, int rank = 0);

    static std::vector<std::string> names();

    // The factory of a model built from the table's arguments as they are: &Table::construct<Model>.
    template<class Model>
    static std::unique_ptr<Product> construct(Args... args)
    {
        return std::make_unique<Model>(std::forward<Args>(args)...);
    }

    // Reads the model name from `dict.key` and builds it.
    static std::unique_ptr<Product> New(const std::string& kind, const Dictionary& dict, const std::string& key,
                                        Args... args);
    // As New, with the model `fallback` where `dict` has no `key`.
    static std::unique_ptr<Product> NewOrDefault(const std::string& kind, const Dictionary& dict,
                                                 const std::string& key, const std::string& fallback, Args... args);

private:
    struct Item
    {
        int rank;
        Factory factory;
    };
    static std::map<std::string, Item>& table();
    static std::unique_ptr<Product> build(const std::string& kind, const std::string& name, const Dictionary& dict,
                                          const std::string& key, Args... args);
};

// Out of the class body (not inline), so that `extern template` keeps every user on the one
// instance the family's library holds.
template<class Base, class... Args>
std::map<std::string, typename RunTimeSelectionTable<Base, Args...>::Item>& RunTimeSelectionTable<Base, Args...>::table()
{
    // Function-local: filled by registrars during static initialisation, in whatever order the
    // libraries' files run them.
    static std::map<std::string, Item> t;
    return t;
}

template<class Base, class... Args>
bool RunTimeSelectionTable<Base, Args...>::add(const std::string& name, Factory factory, int rank)
{
    table().emplace(name, Item{rank, std::move(factory)});
    return true;
}

template<class Base, class... Args>
std::vector<std::string> RunTimeSelectionTable<Base, Args...>::names()
{
    std::vector<std::pair<int, std::string>> ranked;
    for (const auto& [name, item] : table()) ranked.emplace_back(item.rank, name);
    std::sort(ranked.begin(), ranked.end());
    std::vector<std::string> n;
    for (const auto& item : ranked) n.push_back(item.second);
    return n;
}

template<class Base, class... Args>
auto RunTimeSelectionTable<Base, Args...>::build(const std::string& kind, const std::string& name,
                                                 const Dictionary& dict, const std::string& key, Args... args)
    -> std::unique_ptr<Product>
{
    const auto it = table().find(name);
    if (it == table().end())
    {
        const Entry* e = dict.find(key);
        unknownSelection(kind, name, names(), e->file, e->line, dict.where(key));
    }
    return it->second.factory(std::forward<Args>(args)...);
}

template<class Base, class... Args>
auto RunTimeSelectionTable<Base, Args...>::New(const std::string& kind, const Dictionary& dict, const std::string& key,
                                               Args... args) -> std::unique_ptr<Product>
{
    return build(kind, dict.get<std::string>(key), dict, key, std::forward<Args>(args)...);
}

template<class Base, class... Args>
auto RunTimeSelectionTable<Base, Args...>::NewOrDefault(const std::string& kind, const Dictionary& dict,
                                                        const std::string& key, const std::string& fallback,
                                                        Args... args) -> std::unique_ptr<Product>
{
    return build(kind, dict.getOrDefault<std::string>(key, fallback), dict, key, std::forward<Args>(args)...);
}

#define SPHDEM_RTS_CONCAT2(a, b) a##b
#define SPHDEM_RTS_CONCAT(a, b) SPHDEM_RTS_CONCAT2(a, b)

// At namespace scope in a model's source file: adds the factory (and optional rank) to Table
// when the library holding the file is loaded, as OpenFOAM's addToRunTimeSelectionTable does.
#define addToRunTimeSelectionTable(Table, name, ...)                                                   \
    namespace                                                                                          \
    {                                                                                                  \
    [[maybe_unused]] const bool SPHDEM_RTS_CONCAT(registered_, __LINE__) = Table::add(name, __VA_ARGS__); \
    }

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
