#pragma once
// OpenFOAM dictionaries: ordered entries, scoped lookup through parents, regex keys, typed access
// whose errors name the file, the line, the entry and what was expected.

#include "Entry.H"
#include "ValueReader.H"

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace sphdem
{

class Dictionary
{
public:
    explicit Dictionary(std::string name = "", std::string file = "", const Dictionary* parent = nullptr);
    Dictionary(const Dictionary& other);
    Dictionary(Dictionary&& other) noexcept;
    Dictionary& operator=(Dictionary other) noexcept;

    // ---- reading (the parser lives in DictionaryParser) ----
    // Reads a file with OpenFOAM semantics: #include, $variables and #remove are resolved.
    static Dictionary read(const std::filesystem::path& file);
    static Dictionary parse(const std::string& text, const std::string& fileName);
    // An empty ascii dictionary file with its FoamFile header (class dictionary, object name).
    static Dictionary withHeader(const std::string& object);

    // ---- identity ----
    const std::string& name() const { return name_; }
    const std::string& file() const { return file_; }
    int line() const { return line_; }
    void setLocation(const std::string& file, int line) { file_ = file; line_ = line; }
    // "solvers.p" for nested dictionaries, "" for a top-level one.
    std::string scopedName() const;
    // "system/fvSolution: entry 'solvers.p.tolerance'" style context for messages.
    std::string where(const std::string& key) const;
    const Dictionary* parent() const { return parent_; }
    const Dictionary& topLevel() const;

    // ---- lookup ----
    const std::vector<Entry>& entries() const { return entries_; }
    std::vector<Entry>& entries() { return entries_; }
    // Literal keywords first, then patterns (last defined wins); optionally through the parents.
    const Entry* find(const std::string& key, bool recursive = false, bool patterns = true) const;
    Entry* find(const std::string& key);
    // `$` syntax: a.b, a/b, :a.b (from the top), ..a and ../a (from the parent). As in OpenFOAM,
    // values look up literal keywords only ("value $internalField;" must not find a ".*" pattern
    // on the way up), while "$U;" in keyword position may match a pattern such as "(U|k)".
    const Entry* findScoped(const std::string& scopedKey, bool patterns = false) const;
    bool found(const std::string& key) const { return find(key) != nullptr; }
    bool isDict(const std::string& key) const;
    const Dictionary* findDict(const std::string& key) const;
    const Dictionary& subDict(const std::string& key) const;
    std::vector<std::string> keys() const;

    // ---- typed access ----
    template<class T> T get(const std::string& key) const;
    template<class T> T getOrDefault(const std::string& key, const T& value) const;
    // get<T>, then `valid(value)`, else an error saying what was expected ("a value > 0").
    template<class T, class Predicate>
    T getChecked(const std::string& key, Predicate valid, const std::string& expected) const;
    template<class T, class Predicate>
    T getCheckedOrDefault(const std::string& key, const T& value, Predicate valid, const std::string& expected) const;
    // A reader over a primitive entry's tokens (for values of several parts).
    ValueReader reader(const std::string& key) const;
    // Warns about keywords that are not in `known` and names the closest known one.
    void warnUnknownKeys(const std::vector<std::string>& known) const;
    // The same, but an unknown keyword that is a misspelling of a known one is an error: for
    // dictionaries whose optional entries silently change the result (createParticles' regions:
    // a misspelt hydrostatic started the water at p = 0) and whose program is quick to rerun.
    void refuseMisspeltKeys(const std::vector<std::string>& known) const;

    // ---- modification ----
    // Adds or replaces (in place) an entry; with merge, a dictionary merges into an existing one.
    Entry& add(Entry entry, bool merge = true);
    Entry& set(const std::string& key, TokenList tokens);
    template<class T> Entry& set(const std::string& key, const T& value);
    Dictionary& addDict(const std::string& key);
    bool remove(const std::string& key);  // removes every entry the key (or pattern) matches
    void merge(const Dictionary& other);

    // ---- writing (OpenFOAM layout) ----
    void write(std::ostream& os, int indent = 0) const;
    // The whole file: banner, FoamFile header (if present) and entries.
    std::string toFileText() const;
    void writeFile(const std::filesystem::path& path) const;

private:
    void reparentChildren();
    // The entry whose keyword `key` is plausibly a misspelling of (its line goes in the error), or null.
    const Entry* misspeltAs(const std::string& key) const;

    std::string name_;
    std::string file_;
    int line_ = 0;
    const Dictionary* parent_ = nullptr;
    std::vector<Entry> entries_;
};

// "solver" and "solvers" are close: edit distance for misspelling hints.
std::size_t editDistance(const std::string& a, const std::string& b);
// The closest of `candidates` to `word` if it is plausibly a misspelling, else "".
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

// ---------------------------------------------------------------- templates

template<class T>
T Dictionary::get(const std::string& key) const
{
    ValueReader r = reader(key);
    T value = r.read<T>();
    r.expectEnd();
    return value;
}

template<class T>
T Dictionary::getOrDefault(const std::string& key, const T& value) const
{
    const Entry* e = find(key);
    if (!e) return value;
    return get<T>(key);
}

template<class T, class Predicate>
T Dictionary::getChecked(const std::string& key, Predicate valid, const std::string& expected) const
{
    const T value = get<T>(key);
    if (!valid(value)) reader(key).fail("expected " + expected + ", found " + joinTokens(find(key)->tokens()));
    return value;
}

template<class T, class Predicate>
T Dictionary::getCheckedOrDefault(const std::string& key, const T& value, Predicate valid,
                                  const std::string& expected) const
{
    if (!find(key)) return value;
    return getChecked<T>(key, valid, expected);
}

template<class T>
Entry& Dictionary::set(const std::string& key, const T& value)
{
    return set(key, toTokens(value));
}

}  // namespace sphdem
