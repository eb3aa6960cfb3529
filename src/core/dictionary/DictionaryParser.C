#include "DictionaryParser.H"
#include "error/FatalError.H"
#include "fileOps/fileOps.H"

#include <algorithm>
#include <cstdlib>

namespace sphdem
{

namespace fs = std::filesystem;

namespace
{
// A dictionary's entries as tokens (without the enclosing braces, as OpenFOAM splices them).
void appendDictionaryTokens(const Dictionary& dict, int line, TokenList& out)
{
    for (const Entry& sub : dict.entries())
    {
        Token key = sub.isPattern() ? Token{Token::Type::String, sub.keyword()} : Token::word(sub.keyword());
        key.line = line;
        out.push_back(key);
        if (sub.isDict())
        {
            out.push_back(Token::punct('{', line));
            appendDictionaryTokens(sub.dict(), line, out);
            out.push_back(Token::punct('}', line));
        }
        else
        {
            out.insert(out.end(), sub.tokens().begin(), sub.tokens().end());
            out.push_back(Token::punct(';', line));
        }
    }
}
}  // namespace

const std::vector<std::string>& DictionaryParser::supportedDirectives()
{
    static const std::vector<std::string> names{
        "include", "includeIfPresent", "sinclude", "includeEtc", "remove", "inputMode"};
    return names;
}

static std::string supportedList()
{
    std::string s;
    for (const std::string& d : DictionaryParser::supportedDirectives()) s += (s.empty() ? "#" : ", #") + d;
    return s;
}

Dictionary DictionaryParser::parseFile(const fs::path& file)
{
    if (!fs::exists(file)) throw FatalError(file.string(), 0, "file not found");
    if (caseDir_.empty())
    {
        const fs::path dir = fs::absolute(file).parent_path();
        caseDir_ = dir.has_parent_path() ? dir.parent_path() : dir;
    }
    const std::string text = readTextFile(file);
    return parseText(text, file.string());
}

Dictionary DictionaryParser::parseText(const std::string& text, const std::string& fileName)
{
    Dictionary dict("", fileName);
    dict.setLocation(fileName, 1);
    includeStack_.push_back(fileName);
    Tokenizer tok(text, fileName);
    parseBody(dict, tok, true);
    includeStack_.pop_back();
    return dict;
}

void DictionaryParser::addEntry(Dictionary& dict, Entry entry)
{
    // The header of an included file does not replace the including file's header.
    if (includeStack_.size() > 1 && entry.keyword() == "FoamFile") return;
    dict.add(std::move(entry), mergeMode_);
}

void DictionaryParser::parseBody(Dictionary& dict, Tokenizer& tok, bool topLevel)
{
    while (true)
    {
        const Token t = tok.next();
        switch (t.type)
        {
            case Token::Type::EndOfFile:
                if (!topLevel)
                    throw FatalError(tok.fileName(), dict.line(),
                                     "dictionary '" + dict.name() + "' opened here is not closed by '}'");
                return;
            case Token::Type::Punctuation:
                if (t.punctuation == '}')
                {
                    if (topLevel) throw FatalError(tok.fileName(), t.line, "unexpected '}' (no dictionary is open)");
                    return;
                }
                if (t.punctuation == ';') continue;  // empty statement
                throw FatalError(tok.fileName(), t.line, "expected a keyword, found " + t.describe());
            case Token::Type::Directive:
                parseDirective(dict, tok, t);
                continue;
            case Token::Type::Variable:
            {
                // "$dict" in keyword position merges that dictionary's entries here.
                TokenList ignored;
                const Dictionary* source = expandVariable(dict, t, tok.fileName(), ignored, true);
                if (!source)
                    throw FatalError(tok.fileName(), t.line,
                                     "$" + t.text + " in keyword position must name a dictionary");
                const Dictionary copy(*source);
                for (const Entry& e : copy.entries()) addEntry(dict, e);
                if (tok.peek().isPunctuation(';')) tok.next();
                continue;
            }
            case Token::Type::Word:
            case Token::Type::String:
                parseEntryValue(dict, tok, t);
                continue;
            default:
                throw FatalError(tok.fileName(), t.line, "expected a keyword, found " + t.describe());
        }
    }
}

namespace
{
// Keeps `open`, the brackets a value has opened, in step with punctuation token `t`: a value ends
// only at a ';' outside every bracket, and a closing bracket must match the last one opened.
void trackBrackets(std::vector<char>& open, const Token& t, const std::string& file, const std::string& keyword)
{
    const char c = t.punctuation;
    if (c == '(' || c == '[' || c == '{') open.push_back(c);
    else if (c == ')' || c == ']' || c == '}')
    {
        const char expected = c == ')' ? '(' : c == ']' ? '[' : '{';
        if (open.empty() || open.back() != expected)
            throw FatalError(file, t.line, std::string("unbalanced '") + c + "' in entry '" + keyword + "'");
        open.pop_back();
    }
}
}  // namespace

void DictionaryParser::parseSubDictionary(Dictionary& dict, Tokenizer& tok, const Token& keyword)
{
    const Token open = tok.next();
    // Parsed with `dict` as its parent so that $variables see the enclosing scopes.
    Dictionary sub(keyword.text, tok.fileName(), &dict);
    sub.setLocation(tok.fileName(), open.line);
    parseBody(sub, tok, false);
    Entry e(keyword.text, keyword.type == Token::Type::String, std::make_unique<Dictionary>(std::move(sub)));
    e.file = tok.fileName();
    e.line = keyword.line;
    e.begin = keyword.begin;
    e.end = tok.position();
    addEntry(dict, std::move(e));
}

void DictionaryParser::addValueEntry(Dictionary& dict, const Token& keyword, const std::string& file, const ValueSpan& span,
                                     TokenList value, const Dictionary* copyOf)
{
    const bool isPattern = keyword.type == Token::Type::String;
    if (copyOf)
    {
        // "key $dict;" makes a copy of that dictionary.
        Entry copy(keyword.text, isPattern, std::make_unique<Dictionary>(*copyOf));
        copy.file = file;
        copy.line = keyword.line;
        copy.begin = keyword.begin;
        copy.end = span.end;
        addEntry(dict, std::move(copy));
        return;
    }
    Entry e(keyword.text, isPattern, std::move(value));
    e.file = file;
    e.line = keyword.line;
    e.begin = keyword.begin;
    e.end = span.end;
    e.valueBegin = span.valueBegin;
    e.valueEnd = span.valueEnd;
    addEntry(dict, std::move(e));
}

void DictionaryParser::parseEntryValue(Dictionary& dict, Tokenizer& tok, const Token& keyword)
{
    if (tok.peek().isPunctuation('{')) return parseSubDictionary(dict, tok, keyword);

    TokenList value;
    std::vector<char> open;  // bracket stack: the value ends at ';' outside every bracket
    ValueSpan span;
    bool soleVariable = false;
    const Dictionary* variableDict = nullptr;
    int count = 0;
    while (true)
    {
        Token t = tok.next();
        if (t.type == Token::Type::EndOfFile)
            throw FatalError(tok.fileName(), keyword.line,
                             "entry '" + keyword.text + "' is not terminated by ';'"
                                 + (open.empty() ? "" : std::string(" (unclosed '") + open.back() + "')"));
        if (open.empty() && t.isPunctuation(';'))
        {
            span.end = t.end;
            addValueEntry(dict, keyword, tok.fileName(), span, std::move(value),
                          soleVariable && count == 1 ? variableDict : nullptr);
            return;
        }
        if (open.empty() && t.isPunctuation('}'))
            throw FatalError(tok.fileName(), t.line, "expected ';' to end entry '" + keyword.text + "', found '}'");
        if (count == 0) span.valueBegin = t.begin;
        span.valueEnd = t.end;
        ++count;
        if (t.type == Token::Type::Punctuation)
        {
            trackBrackets(open, t, tok.fileName(), keyword.text);
            value.push_back(std::move(t));
        }
        else if (t.type == Token::Type::Variable)
        {
            soleVariable = count == 1;
            const std::size_t first = value.size();
            variableDict = expandVariable(dict, t, tok.fileName(), value);
            if (first < value.size()) value[first].spaceBefore = t.spaceBefore;
        }
        else if (t.type == Token::Type::Directive)
        {
            throw FatalError(tok.fileName(), t.line,
                             "directive '#" + t.text + "' in the value of entry '" + keyword.text
                                 + "' is not supported (supported: " + supportedList() + ")");
        }
        else value.push_back(std::move(t));
    }
}

const Dictionary* DictionaryParser::expandVariable(const Dictionary& dict, const Token& var, const std::string& file,
                                                   TokenList& out, bool patterns) const
{
    const Entry* e = dict.findScoped(var.text, patterns);
    if (!e)
    {
        // OpenFOAM falls back to the environment for unknown variables.
        if (const char* env = std::getenv(var.text.c_str()))
        {
            Token w = Token::word(env, var.line);
            out.push_back(w);
            return nullptr;
        }
        throw FatalError(file, var.line, "variable $" + var.text + " is not defined (looked in '"
                                             + (dict.scopedName().empty() ? "top level" : dict.scopedName())
                                             + "' and the dictionaries around it)");
    }
    if (e->isDict())
    {
        // In a value, a dictionary expands to its entries.
        appendDictionaryTokens(e->dict(), var.line, out);
        return &e->dict();
    }
    for (Token t : e->tokens())
    {
        t.line = var.line;
        out.push_back(std::move(t));
    }
    return nullptr;
}

fs::path DictionaryParser::resolveIncludeName(const std::string& name, const std::string& fromFile,
                                              const Token& at) const
{
    std::string expanded;
    try
    {
        expanded = expandEnvironment(name, [&](const std::string& var, std::string& value) {
            if (var == "FOAM_CASE") { value = caseDir_.string(); return true; }
            return false;
        });
    }
    catch (const FatalError& e)
    {
        throw FatalError(fromFile, at.line, e.message());
    }
    const std::pair<const char*, const char*> tags[] = {
        {"<case>", ""}, {"<system>", "system"}, {"<constant>", "constant"}};
    for (const auto& [tag, sub] : tags)
    {
        const std::string t(tag);
        if (expanded.compare(0, t.size(), t) == 0)
            expanded = (caseDir_ / sub).string() + expanded.substr(t.size());
    }
    fs::path path(expanded);
    if (path.is_relative()) path = fs::path(fromFile).parent_path() / path;
    return path;
}

void DictionaryParser::includeFile(Dictionary& dict, const fs::path& file, bool optional, const Token& at,
                                   const std::string& from)
{
    if (!fs::exists(file) || fs::is_directory(file))
    {
        if (optional) return;
        throw FatalError(from, at.line, "#" + at.text + ": file '" + file.string() + "' not found");
    }
    if (std::count(includeStack_.begin(), includeStack_.end(), file) > 0)
        throw FatalError(from, at.line, "#" + at.text + " of '" + file.string() + "' includes itself");
    const std::string text = readTextFile(file);
    includeStack_.push_back(file);
    Tokenizer inner(text, file.string());
    parseBody(dict, inner, true);
    includeStack_.pop_back();
}

void DictionaryParser::parseDirective(Dictionary& dict, Tokenizer& tok, const Token& directive)
{
    const std::string& name = directive.text;
    const auto argument = [&](const char* what) {
        const Token arg = tok.next();
        if (!arg.isWordOrString())
            throw FatalError(tok.fileName(), directive.line,
                             "#" + name + " expects " + what + ", found " + arg.describe());
        return arg;
    };
    if (name == "include" || name == "includeIfPresent" || name == "sinclude")
    {
        const Token file = argument("a file name");
        includeFile(dict, resolveIncludeName(file.text, tok.fileName(), directive), name != "include", directive,
                    tok.fileName());
    }
    else if (name == "includeEtc")
    {
        const Token file = argument("a file name");
        const char* project = std::getenv("WM_PROJECT_DIR");
        if (!project)
            throw FatalError(tok.fileName(), directive.line,
                             "#includeEtc \"" + file.text + "\" needs WM_PROJECT_DIR (an OpenFOAM installation)");
        includeFile(dict, fs::path(project) / "etc" / file.text, false, directive, tok.fileName());
    }
    else if (name == "remove")
    {
        if (tok.peek().isPunctuation('('))
        {
            tok.next();
            while (!tok.peek().isPunctuation(')'))
            {
                const Token key = tok.next();
                if (key.type == Token::Type::EndOfFile)
                    throw FatalError(tok.fileName(), directive.line, "#remove ( ... is not closed by ')'");
                dict.remove(key.text);
            }
            tok.next();
        }
        else dict.remove(argument("a keyword or a list of keywords").text);
    }
    else if (name == "inputMode")
    {
        const Token mode = argument("merge, overwrite or default");
        if (mode.text == "merge" || mode.text == "default") mergeMode_ = true;
        else if (mode.text == "overwrite") mergeMode_ = false;
        else
            throw FatalError(tok.fileName(), directive.line,
                             "#inputMode " + mode.text + " is not supported (supported: merge, overwrite, default)");
    }
    else
    {
        throw FatalError(tok.fileName(), directive.line,
                         "directive '#" + name + "' is not supported (supported: " + supportedList() + ")");
    }
}

}  // namespace sphdem
