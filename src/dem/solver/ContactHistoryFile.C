#include "ContactHistoryFile.H"
#include "dictionary/Dictionary.H"
#include "error/FatalError.H"

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>

namespace sphdem
{

namespace fs = std::filesystem;

namespace
{
template<std::size_t N>
TokenList idList(const std::vector<std::array<label, N>>& keys)
{
    TokenList t{Token::punct('(')};
    for (const auto& k : keys)
        for (label v : k) t.push_back(toTokens(v)[0]);
    t.push_back(Token::punct(')'));
    return t;
}

template<int Dim>
TokenList springList(const std::vector<Vector<Dim>>& springs)
{
    TokenList t{Token::punct('(')};
    for (const auto& s : springs)
    {
        const TokenList v = toTokens(s);
        t.insert(t.end(), v.begin(), v.end());
    }
    t.push_back(Token::punct(')'));
    return t;
}

template<std::size_t N>
std::vector<std::array<label, N>> idTuples(const std::vector<label>& flat)
{
    std::vector<std::array<label, N>> keys(flat.size() / N);
    for (std::size_t k = 0; k < keys.size(); ++k)
        std::copy_n(flat.begin() + long(N * k), N, keys[k].begin());
    return keys;
}
}  // namespace

template<int Dim>
void ContactHistoryFile<Dim>::write(const fs::path& file) const
{
    Dictionary d = Dictionary::withHeader("contactHistory");
    d.set("pairSprings", std::string("lowerIdFirst"));
    d.set("grainPairs", idList(grainPairs));
    d.set("grainPairSprings", springList<Dim>(grainPairSprings));
    d.set("wallContacts", idList(wallContacts));
    d.set("wallContactSprings", springList<Dim>(wallContactSprings));
    d.writeFile(file);
}

namespace
{
// Pairs (lower, higher) of ids >= 0 that GrainPairs::key orders as the file does, each once;
// wall contacts of grain ids and wall indices >= 0, each once.
void checkIds(const Dictionary& d, const std::vector<std::array<label, 2>>& pairs,
              const std::vector<std::array<label, 3>>& walls)
{
    const auto refuse = [&](const std::string& key, const std::string& what) {
        throw FatalError(d.file(), d.find(key)->line, "entry '" + key + "': " + what + " (a damaged file)");
    };
    for (const auto& [a, b] : pairs)
        if (a < 0 || a >= b || b > label(0xffffffffu))
            refuse("grainPairs", "expected pairs of grain ids (lower higher), found (" + std::to_string(a) + " " + std::to_string(b) + ")");
    if (std::set<std::array<label, 2>>(pairs.begin(), pairs.end()).size() != pairs.size()) refuse("grainPairs", "a pair is listed twice");
    for (const auto& [id, wall, feature] : walls)
        if (id < 0 || wall < 0) refuse("wallContacts", "expected (grain id, wall index, feature) >= 0, found (" + std::to_string(id) + " " + std::to_string(wall) + " ...)");
    if (std::set<std::array<label, 3>>(walls.begin(), walls.end()).size() != walls.size()) refuse("wallContacts", "a contact is listed twice");
}
}  // namespace

template<int Dim>
ContactHistoryFile<Dim> ContactHistoryFile<Dim>::read(const fs::path& file)
{
    const Dictionary d = Dictionary::read(file);
    const auto ids = d.get<std::vector<label>>("grainPairs");
    const auto wallIds = d.get<std::vector<label>>("wallContacts");
    ContactHistoryFile h;
    h.grainPairSprings = d.get<std::vector<Vector<Dim>>>("grainPairSprings");
    h.wallContactSprings = d.get<std::vector<Vector<Dim>>>("wallContactSprings");
    if (ids.size() != 2 * h.grainPairSprings.size() || wallIds.size() != 3 * h.wallContactSprings.size())
        throw FatalError(file.string(), 0, "the id and spring lists have different lengths (a damaged file)");
    h.grainPairs = idTuples<2>(ids);
    h.wallContacts = idTuples<3>(wallIds);
    checkIds(d, h.grainPairs, h.wallContacts);
    if (d.found("pairSprings") && d.get<std::string>("pairSprings") != "lowerIdFirst")
        throw FatalError(file.string(), d.find("pairSprings")->line, "entry 'pairSprings': expected lowerIdFirst, found "
                                                                         + d.get<std::string>("pairSprings"));
    h.lowerIdFirst = d.found("pairSprings");
    return h;
}

template<int Dim>
void ContactHistoryFile<Dim>::orientByIds(const std::vector<label>& inFileOrder)
{
    if (lowerIdFirst) return;
    std::unordered_map<label, std::size_t> position;
    for (std::size_t i = 0; i < inFileOrder.size(); ++i) position.emplace(inFileOrder[i], i);
    for (std::size_t k = 0; k < grainPairs.size(); ++k)
    {
        const auto a = position.find(grainPairs[k][0]), b = position.find(grainPairs[k][1]);
        if (a != position.end() && b != position.end() && a->second > b->second) grainPairSprings[k] = -grainPairSprings[k];
    }
    lowerIdFirst = true;
}

namespace
{
// Appends other's (key, spring) records whose key `keys` lacks, then sorts by key: the order
// GrainPairs and WallContactHistory keep (a key (a, b) sorts as GrainPairs::key(a, b) does).
template<class Key, class Spring>
void mergeSorted(std::vector<Key>& keys, std::vector<Spring>& springs, const std::vector<Key>& otherKeys,
                 const std::vector<Spring>& otherSprings)
{
    std::map<Key, Spring> all;
    for (std::size_t k = 0; k < keys.size(); ++k) all.emplace(keys[k], springs[k]);
    for (std::size_t k = 0; k < otherKeys.size(); ++k) all.emplace(otherKeys[k], otherSprings[k]);
    keys.clear();
    springs.clear();
    for (const auto& [key, spring] : all) keys.push_back(key), springs.push_back(spring);
}
}  // namespace

template<int Dim>
void ContactHistoryFile<Dim>::merge(const ContactHistoryFile& other)
{
    if (!lowerIdFirst || !other.lowerIdFirst)
        throw FatalError("contact histories are merged only once their springs are turned by ids (orientByIds)");
    mergeSorted(grainPairs, grainPairSprings, other.grainPairs, other.grainPairSprings);
    mergeSorted(wallContacts, wallContactSprings, other.wallContacts, other.wallContactSprings);
}

template struct ContactHistoryFile<2>;
template struct ContactHistoryFile<3>;

}  // namespace sphdem
