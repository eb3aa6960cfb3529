#pragma once
// Reads OpenFOAM dictionary syntax into a Dictionary, resolving what foamDictionary -expand resolves:
// #include, #includeIfPresent (#sinclude), #includeEtc, #remove, #inputMode merge/overwrite,
// $variable, ${variable}, scoped $a.b, $:a.b, $..a, $../a, and dictionary-valued variables.
// Every other directive (#calc, #codeStream, #includeFunc, #eval, #if, ...) stops with
// "file:line: directive '#x' is not supported".

#include "Dictionary.H"
#include "Tokenizer.H"

#include <filesystem>
#include <string>
#include <vector>

namespace sphdem
{

class DictionaryParser
{
public:
    // The case directory behind $FOAM_CASE and <case>; by default the parent of the file's folder.
    void setCaseDirectory(const std::filesystem::path& dir) { caseDir_ = dir; }

    Dictionary parseFile(const std::filesystem::path& file);
    Dictionary parseText(const std::string& text, const std::string& fileName);

    // The directives this parser resolves.
    static const std::vector<std::string>& supportedDirectives();

private:
    void parseBody(Dictionary& dict, Tokenizer& tok, bool topLevel);
    void parseDirective(Dictionary& dict, Tokenizer& tok, const Token& directive);
    void includeFile(Dictionary& dict, const std::filesystem::path& file, bool optional, const Token& at,
                     const std::string& from);
    void parseEntryValue(Dictionary& dict, Tokenizer& tok, const Token& keyword);
    // "keyword { ... }": the sub-dictionary up to its '}' (the next token is its '{').
    void parseSubDictionary(Dictionary& dict, Tokenizer& tok, const Token& keyword);
    // Where a primitive entry lies in its file: its value's first and past-last characters, and
    // past its ';'.
    struct ValueSpan
    {
        std::size_t valueBegin = 0, valueEnd = 0, end = 0;
    };
    // Adds the entry read off `value`; or, for "key $dict;", a copy of that dictionary (`copyOf`).
    void addValueEntry(Dictionary& dict, const Token& keyword, const std::string& file, const ValueSpan& span,
                       TokenList value, const Dictionary* copyOf);
    // Appends a variable's expansion to `out`; returns the dictionary if it names one.
    const Dictionary* expandVariable(const Dictionary& dict, const Token& var, const std::string& file,
                                     TokenList& out, bool patterns = false) const;
    std::filesystem::path resolveIncludeName(const std::string& name, const std::string& fromFile,
                                             const Token& at) const;
    void addEntry(Dictionary& dict, Entry entry);

    std::filesystem::path caseDir_;
    std::vector<std::filesystem::path> includeStack_;
    bool mergeMode_ = true;
};

}  // namespace sphdem
