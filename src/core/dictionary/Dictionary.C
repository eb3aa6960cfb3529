#include "Dictionary.H"
#include "DictionaryParser.H"
#include "error/FatalError.H"
#include "fileOps/fileOps.H"

#include <algorithm>
#include <ostream>
#include <sstream>

namespace sphdem
{

Dictionary::Dictionary(std::string name, std::string file, const Dictionary* parent)
    : name_(std::move(name)), file_(std::move(file)), parent_(parent)
{}

Dictionary::Dictionary(const Dictionary& other)
    : name_(other.name_), file_(other.file_), line_(other.line_), parent_(nullptr), entries_(other.entries_)
{
    reparentChildren();
}

Dictionary::Dictionary(Dictionary&& other) noexcept
    : name_(std::move(other.name_)), file_(std::move(other.file_)), line_(other.line_), parent_(other.parent_),
      entries_(std::move(other.entries_))
{
    reparentChildren();
}

Dictionary& Dictionary::operator=(Dictionary other) noexcept
{
    std::swap(name_, other.name_);
    std::swap(file_, other.file_);
    std::swap(line_, other.line_);
    std::swap(entries_, other.entries_);
    reparentChildren();
    return *this;
}

void Dictionary::reparentChildren()
{
    for (Entry& e : entries_)
        if (e.isDict()) e.dict().parent_ = this;
}

Dictionary Dictionary::read(const std::filesystem::path& file)
{
    return DictionaryParser().parseFile(file);
}

Dictionary Dictionary::parse(const std::string& text, const std::string& fileName)
{
    return DictionaryParser().parseText(text, fileName);
}

Dictionary Dictionary::withHeader(const std::string& object)
{
    Dictionary d;
    Dictionary& header = d.addDict("FoamFile");
    header.set("version", 2.0);
    header.set("format", std::string("ascii"));
    header.set("class", std::string("dictionary"));
    header.set("object", object);
    return d;
}

std::string Dictionary::scopedName() const
{
    if (!parent_) return "";
    const std::string up = parent_->scopedName();
    return up.empty() ? name_ : up + "." + name_;
}

std::string Dictionary::where(const std::string& key) const
{
    const std::string scope = scopedName();
    return "entry '" + (scope.empty() ? key : scope + "." + key) + "'";
}

const Dictionary& Dictionary::topLevel() const
{
    const Dictionary* d = this;
    while (d->parent_) d = d->parent_;
    return *d;
}

const Entry* Dictionary::find(const std::string& key, bool recursive, bool patterns) const
{
    for (const Entry& e : entries_)
        if (e.keyword() == key) return &e;
    if (patterns)
        for (auto it = entries_.rbegin(); it != entries_.rend(); ++it)
            if (it->isPattern() && it->matches(key)) return &*it;
    if (recursive && parent_) return parent_->find(key, true, patterns);
    return nullptr;
}

Entry* Dictionary::find(const std::string& key)
{
    return const_cast<Entry*>(static_cast<const Dictionary*>(this)->find(key, false));
}

namespace
{
// Splits "a.b", "a/b", "../a" into components; ".." components mean "parent".
std::vector<std::string> splitScope(const std::string& path)
{
    std::vector<std::string> parts;
    const char sep = path.find('/') != std::string::npos ? '/' : '.';
    std::string current;
    for (char c : path)
    {
        if (c == sep)
        {
            parts.push_back(current);
            current.clear();
        }
        else current += c;
    }
    parts.push_back(current);
    if (sep == '.')
    {
        // "..a" splits into "", "", "a": each empty part after the first means one level up.
        std::vector<std::string> out;
        std::size_t i = 0;
        if (!parts.empty() && parts[0].empty())
        {
            ++i;
            while (i < parts.size() && parts[i].empty())
            {
                out.push_back("..");
                ++i;
            }
        }
        for (; i < parts.size(); ++i) out.push_back(parts[i]);
        return out;
    }
    return parts;
}
}  // namespace

const Entry* Dictionary::findScoped(const std::string& scopedKey, bool patterns) const
{
    if (scopedKey.empty()) return nullptr;
    if (scopedKey[0] != ':' && scopedKey[0] != '.' && scopedKey.compare(0, 3, "../") != 0)
        if (const Entry* literal = find(scopedKey, true, patterns)) return literal;

    const Dictionary* scope = this;
    std::string path = scopedKey;
    bool recursiveFirst = true;
    if (path[0] == ':')
    {
        scope = &topLevel();
        path = path.substr(1);
        recursiveFirst = false;
    }
    const std::vector<std::string> parts = splitScope(path);
    for (std::size_t i = 0; i < parts.size(); ++i)
    {
        const std::string& part = parts[i];
        if (part == "..")
        {
            if (!scope->parent_) return nullptr;
            scope = scope->parent_;
            recursiveFirst = false;
            continue;
        }
        if (part == "." || part.empty())
        {
            recursiveFirst = false;
            continue;
        }
        const Entry* e = scope->find(part, recursiveFirst, patterns);
        recursiveFirst = false;
        if (!e) return nullptr;
        if (i + 1 == parts.size()) return e;
        if (!e->isDict()) return nullptr;
        scope = &e->dict();
    }
    return nullptr;
}

bool Dictionary::isDict(const std::string& key) const
{
    const Entry* e = find(key);
    return e && e->isDict();
}

const Dictionary* Dictionary::findDict(const std::string& key) const
{
    const Entry* e = find(key);
    return e && e->isDict() ? &e->dict() : nullptr;
}

const Dictionary& Dictionary::subDict(const std::string& key) const
{
    const Entry* e = find(key);
    if (!e)
    {
        const Entry* near = misspeltAs(key);
        throw FatalError(near ? near->file : file_, near ? near->line : line_,
                         where(key) + ": sub-dictionary not found (expected '" + key + " { ... }'"
                             + (near ? "; found '" + near->keyword() + "': misspelt?)" : ")"));
    }
    if (!e->isDict()) throw FatalError(e->file, e->line, where(key) + ": expected a sub-dictionary '{ ... }', found a value");
    return e->dict();
}

const Entry* Dictionary::misspeltAs(const std::string& key) const
{
    const std::string hint = closestMatch(key, keys());
    return hint.empty() ? nullptr : find(hint);
}

std::vector<std::string> Dictionary::keys() const
{
    std::vector<std::string> k;
    for (const Entry& e : entries_) k.push_back(e.keyword());
    return k;
}

ValueReader Dictionary::reader(const std::string& key) const
{
    const Entry* e = find(key);
    if (!e)
    {
        // Where it belongs: the misspelt entry's line, else the sub-dictionary's (a top level has none).
        const Entry* near = misspeltAs(key);
        const std::string expected = " (expected '" + key + " <value>;' "
                                     + (parent_ ? "in the sub-dictionary '" + name_ + "' that starts here)" : "at the top level)");
        throw FatalError(near ? near->file : file_, near ? near->line : parent_ ? line_ : 0,
                         where(key) + " is missing" + (near ? " (found '" + near->keyword() + "': misspelt?)" : expected));
    }
    if (e->isDict()) throw FatalError(e->file, e->line, where(key) + ": expected a value, found a sub-dictionary");
    return ValueReader(e->tokens(), e->file, e->line, where(key));
}

std::size_t editDistance(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t up = row[j];
            const std::size_t cost = std::tolower(a[i - 1]) == std::tolower(b[j - 1]) ? 0 : 1;
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + cost});
            diagonal = up;
        }
    }
    return row[b.size()];
}

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates)
{
    // A plausible misspelling: at most a third of the letters (at least one) differ, and fewer
    // than the word has, so that short words get no random hint.
    std::string best;
    std::size_t bestDistance = std::min(std::max<std::size_t>(1, word.size() / 3), word.size() - (word.empty() ? 0 : 1)) + 1;
    for (const std::string& c : candidates)
    {
        const std::size_t d = editDistance(word, c);
        if (d < bestDistance && c != word)
        {
            bestDistance = d;
            best = c;
        }
    }
    return best;
}

void Dictionary::warnUnknownKeys(const std::vector<std::string>& known) const
{
    for (const Entry& e : entries_)
    {
        if (e.isPattern() || std::find(known.begin(), known.end(), e.keyword()) != known.end()) continue;
        const std::string hint = closestMatch(e.keyword(), known);
        warning(locationPrefix(e.file, e.line) + where(e.keyword()) + " is not used"
                + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
    }
}

void Dictionary::refuseMisspeltKeys(const std::vector<std::string>& known) const
{
    for (const Entry& e : entries_)
    {
        if (e.isPattern() || std::find(known.begin(), known.end(), e.keyword()) != known.end()) continue;
        const std::string hint = closestMatch(e.keyword(), known);
        if (!hint.empty())
            throw FatalError(e.file, e.line, where(e.keyword()) + " is not a keyword here: did you mean '" + hint + "'?");
    }
    warnUnknownKeys(known);
}

Entry& Dictionary::add(Entry entry, bool merge)
{
    for (Entry& existing : entries_)
    {
        if (existing.keyword() != entry.keyword()) continue;
        if (merge && existing.isDict() && entry.isDict())
        {
            existing.dict().merge(entry.dict());
            return existing;
        }
        existing = std::move(entry);
        if (existing.isDict())
        {
            existing.dict().parent_ = this;
            existing.dict().name_ = existing.keyword();
        }
        return existing;
    }
    entries_.push_back(std::move(entry));
    Entry& added = entries_.back();
    if (added.isDict())
    {
        added.dict().parent_ = this;
        added.dict().name_ = added.keyword();
    }
    return added;
}

Entry& Dictionary::set(const std::string& key, TokenList tokens)
{
    Entry e(key, false, std::move(tokens));
    e.file = file_;
    return add(std::move(e), false);
}

Dictionary& Dictionary::addDict(const std::string& key)
{
    auto d = std::make_unique<Dictionary>(key, file_);
    return add(Entry(key, false, std::move(d)), true).dict();
}

bool Dictionary::remove(const std::string& key)
{
    const auto before = entries_.size();
    const Entry pattern(key, true, TokenList{});  // "#remove" takes regular expressions too
    entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                  [&](const Entry& e) { return e.keyword() == key || (!e.isPattern() && pattern.matches(e.keyword())); }),
                   entries_.end());
    reparentChildren();
    return entries_.size() != before;
}

void Dictionary::merge(const Dictionary& other)
{
    for (const Entry& e : other.entries_) add(e, true);
}

void Dictionary::write(std::ostream& os, int indent) const
{
    const std::string pad(std::size_t(indent) * 4, ' ');
    for (const Entry& e : entries_)
    {
        const std::string key = e.isPattern() ? Token{Token::Type::String, e.keyword()}.toString() : e.keyword();
        if (e.isDict())
        {
            os << pad << key << '\n' << pad << "{\n";
            e.dict().write(os, indent + 1);
            os << pad << "}\n";
        }
        else
        {
            // OpenFOAM aligns values at column 16.
            os << pad << key;
            if (!e.tokens().empty())
                os << std::string(key.size() < 15 ? 16 - key.size() : 1, ' ') << joinTokens(e.tokens());
            os << ";\n";
        }
    }
}

std::string Dictionary::toFileText() const
{
    std::ostringstream os;
    os << "/*--------------------------------*- C++ -*----------------------------------*\\\n"
          "  sphdem: SPH-DEM solid-liquid flow                                           \n"
          "\\*---------------------------------------------------------------------------*/\n";
    if (const Dictionary* header = findDict("FoamFile"))
    {
        os << "FoamFile\n{\n";
        header->write(os, 1);
        os << "}\n// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
    }
    Dictionary body(*this);
    body.remove("FoamFile");
    body.write(os, 0);
    os << "\n// ************************************************************************* //\n";
    return os.str();
}

void Dictionary::writeFile(const std::filesystem::path& path) const
{
    const std::string text = toFileText();
    writeFileAtomically(path, [&](std::ostream& os) { os << text; });
}

}  // namespace sphdem
