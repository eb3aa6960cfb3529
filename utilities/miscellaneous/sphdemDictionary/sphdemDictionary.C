// sphdemDictionary: query and edit OpenFOAM-syntax dictionaries, as OpenFOAM's foamDictionary.
// Edits are made in the text itself, so comments and layout of the file survive, and the result
// is parsed again before it replaces the file (atomically): a broken edit never reaches the disk.

#include "dictionary/DictionaryParser.H"
#include "error/FatalError.H"
#include "fileOps/fileOps.H"
#include "global/ArgList.H"

#include <iostream>

using namespace sphdem;

namespace
{

std::vector<std::string> splitPath(const std::string& path)
{
    std::vector<std::string> parts;
    std::string current;
    const char sep = path.find('/') != std::string::npos ? '/' : '.';
    for (char c : path)
    {
        if (c == sep)
        {
            if (!current.empty()) parts.push_back(current);
            current.clear();
        }
        else current += c;
    }
    if (!current.empty()) parts.push_back(current);
    return parts;
}

struct Located
{
    const Dictionary* parent = nullptr;  // deepest dictionary that exists on the path
    const Entry* entry = nullptr;        // the entry itself, if it exists
    std::size_t depth = 0;               // path components that exist
};

Located locate(const Dictionary& top, const std::vector<std::string>& parts)
{
    Located l;
    l.parent = &top;
    for (std::size_t i = 0; i < parts.size(); ++i)
    {
        const Entry* e = l.parent->find(parts[i]);
        if (!e) return l;
        l.depth = i + 1;
        if (i + 1 == parts.size())
        {
            l.entry = e;
            return l;
        }
        if (!e->isDict()) throw FatalError("'" + parts[i] + "' is not a sub-dictionary");
        l.parent = &e->dict();
    }
    return l;
}

// Byte offset of the '}' that closes a dictionary entry.
std::size_t closingBrace(const std::string& text, const Entry& dictEntry)
{
    std::size_t p = dictEntry.end;
    while (p > 0 && text[p - 1] != '}') --p;
    return p - 1;
}

std::string entryText(const std::vector<std::string>& parts, std::size_t from, const std::string& value, int indent)
{
    const std::string pad(std::size_t(indent) * 4, ' ');
    if (from + 1 == parts.size())
    {
        const std::string& key = parts[from];
        if (!value.empty() && value.front() == '{') return pad + key + "\n" + pad + value + "\n";
        return pad + key + std::string(key.size() < 15 ? 16 - key.size() : 1, ' ') + value + ";\n";
    }
    return pad + parts[from] + "\n" + pad + "{\n" + entryText(parts, from + 1, value, indent + 1) + pad + "}\n";
}

int depthOf(const Dictionary* d)
{
    int n = 0;
    for (; d && d->parent(); d = d->parent()) ++n;
    return n;
}

std::string edit(const std::string& text, const Dictionary& top, const std::string& file, const std::string& path,
                 const std::string* newValue)
{
    const std::vector<std::string> parts = splitPath(path);
    if (parts.empty()) throw FatalError("-entry: empty entry name");
    const Located l = locate(top, parts);
    if (l.entry && l.entry->file != file)
        throw FatalError(file, 0, "entry '" + path + "' comes from the included file '" + l.entry->file
                                      + "': edit that file instead");
    std::string out = text;
    if (!newValue)  // remove
    {
        if (!l.entry) throw FatalError(file, 0, "entry '" + path + "' not found; nothing to remove");
        std::size_t b = l.entry->begin, e = l.entry->end;
        while (b > 0 && (text[b - 1] == ' ' || text[b - 1] == '\t')) --b;
        if (e < text.size() && text[e] == '\n') ++e;
        return out.erase(b, e - b);
    }
    const std::string& value = *newValue;
    if (l.entry)
    {
        if (!l.entry->isDict() && !l.entry->tokens().empty() && (value.empty() || value.front() != '{'))
            return out.replace(l.entry->valueBegin, l.entry->valueEnd - l.entry->valueBegin, value);
        std::size_t b = l.entry->begin;
        while (b > 0 && (text[b - 1] == ' ' || text[b - 1] == '\t')) --b;
        std::size_t e = l.entry->end;
        if (e < text.size() && text[e] == '\n') ++e;
        return out.replace(b, e - b, entryText(parts, parts.size() - 1, value, depthOf(l.parent)));
    }
    // New entry (and any missing sub-dictionaries) at the end of the deepest existing dictionary.
    const std::string added = entryText(parts, l.depth, value, depthOf(l.parent));
    if (!l.parent->parent()) return out + (out.empty() || out.back() == '\n' ? "" : "\n") + added;
    const Entry* parentEntry = l.parent->parent()->find(l.parent->name());
    if (!parentEntry || parentEntry->file != file)
        throw FatalError(file, 0, "dictionary '" + l.parent->scopedName() + "' comes from an included file");
    std::size_t at = closingBrace(text, *parentEntry);
    while (at > 0 && (text[at - 1] == ' ' || text[at - 1] == '\t')) --at;
    return out.insert(at, added);
}

// -set, -add or -remove on -entry, in the file's text; the result is parsed before it replaces
// the file, so that a bad edit never reaches the disk.
void editInPlace(const ArgList& args, const Dictionary& dict, const std::string& file)
{
    if (!args.found("entry")) throw FatalError("sphdemDictionary: -set, -add and -remove need -entry <name>");
    const std::string text = readTextFile(file);
    std::string value;
    if (!args.found("remove")) value = args.option(args.found("set") ? "set" : "add");
    // A value over a whole sub-dictionary ("functions 3;") is a slip of -entry, not an edit.
    const Located target = locate(dict, splitPath(args.option("entry")));
    if (args.found("set") && target.entry && target.entry->isDict() && value.find('{') == std::string::npos)
        throw FatalError(file, target.entry->line, "entry '" + args.option("entry") + "' is a sub-dictionary: -set '" + value
                                                       + "' would replace all of it with a value. Set one of its entries (-entry "
                                                       + args.option("entry") + "/<name>), give a dictionary ('{ ... }'), or -remove it first");
    const std::string edited = edit(text, dict, file, args.option("entry"), args.found("remove") ? nullptr : &value);
    DictionaryParser check;
    check.setCaseDirectory(args.caseDir());
    check.parseText(edited, file);
    writeFileAtomically(file, [&](std::ostream& os) { os << edited; });
}

// -entry: its keywords (-keywords), its value (-value), or the entry as written.
void printEntry(const ArgList& args, const Dictionary& dict, const std::string& file)
{
    const std::vector<std::string> parts = splitPath(args.option("entry"));
    const Located l = locate(dict, parts);
    if (!l.entry) throw FatalError(file, 0, "entry '" + args.option("entry") + "' not found");
    if (args.found("keywords"))
    {
        if (!l.entry->isDict()) throw FatalError(file, l.entry->line, "entry '" + args.option("entry") + "' is not a dictionary");
        for (const std::string& k : l.entry->dict().keys()) std::cout << k << '\n';
    }
    else if (args.found("value"))
    {
        if (l.entry->isDict()) l.entry->dict().write(std::cout, 0);
        else std::cout << joinTokens(l.entry->tokens()) << '\n';
    }
    else
    {
        Dictionary one;
        one.add(*l.entry);
        one.write(std::cout, 0);
    }
}

}  // namespace

int main(int argc, char** argv)
{
    try
    {
        ArgList args("sphdemDictionary", "Query and edit dictionaries in OpenFOAM syntax (as foamDictionary).");
        args.addArgument("file", "the dictionary file");
        args.addOption("entry", "name", "Select an entry; nested names as a/b/c or a.b.c");
        args.addBoolOption("value", "Print the value of the entry only");
        args.addBoolOption("keywords", "List the keywords of the dictionary (or of -entry)");
        args.addBoolOption("expand", "Print the file with #include and $variables resolved");
        args.addOption("set", "value", "Set the -entry to value (added if missing), editing the file in place", "Editing");
        args.addOption("add", "value", "Add the -entry with value (replaces an existing one)", "Editing");
        args.addBoolOption("remove", "Remove the -entry from the file", "Editing");
        args.addNote("Examples:\n  sphdemDictionary system/controlDict -entry endTime -value\n"
                     "  sphdemDictionary system/fvSolution -entry solvers/p/tolerance -set 1e-8\n"
                     "  sphdemDictionary constant/g -expand");
        if (!args.parse(argc, argv)) return 0;

        const std::string file = (args.caseDir() / args.argument(0)).lexically_normal().string();
        DictionaryParser parser;
        parser.setCaseDirectory(args.caseDir());
        const Dictionary dict = parser.parseFile(file);

        if (args.found("set") || args.found("add") || args.found("remove")) editInPlace(args, dict, file);
        else if (args.found("entry")) printEntry(args, dict, file);
        else if (args.found("keywords"))
        {
            for (const std::string& k : dict.keys()) std::cout << k << '\n';
        }
        else std::cout << dict.toFileText();
        return 0;
    }
    catch (const std::exception& e)
    {
        return reportFatalError(e);
    }
}
