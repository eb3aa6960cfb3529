#pragma once
// One lexical token of OpenFOAM dictionary syntax. Primitive entries are token streams,
// as in OpenFOAM, so that expansion and rewriting work on tokens, not on text.

#include <cstdint>
#include <string>
#include <vector>

namespace sphdem
{

struct Token
{
    enum class Type
    {
        Punctuation,  // ; ( ) [ ] { } , : = + - * /
        Word,         // bare word, also switches (yes/no/on/off/true/false)
        String,       // "quoted"
        Verbatim,     // #{ ... #}
        Label,        // integer
        Scalar,       // floating point
        Variable,     // $name, ${name}, $:a.b, $../a   (text holds the name without '$')
        Directive,    // #include, #remove, ...           (text holds the name without '#')
        EndOfFile
    };

    Type type = Type::EndOfFile;
    std::string text;         // word/string/variable/directive content; original spelling of numbers
    char punctuation = 0;
    std::int64_t label = 0;
    double scalar = 0;
    int line = 0;
    std::size_t begin = 0;    // byte range in the source text, for in-place editing
    std::size_t end = 0;
    bool spaceBefore = true;  // whitespace preceded it in the source (kept when rewriting)

    bool isPunctuation(char c) const { return type == Type::Punctuation && punctuation == c; }
    bool isNumber() const { return type == Type::Label || type == Type::Scalar; }
    bool isWordOrString() const { return type == Type::Word || type == Type::String; }
    double number() const { return type == Type::Label ? double(label) : scalar; }

    // How the token is written back in dictionary syntax.
    std::string toString() const;
    // A short description for error messages: "word 'abc'", "';'", "end of file".
    std::string describe() const;

    static Token punct(char c, int line = 0);
    static Token word(const std::string& w, int line = 0);
};

using TokenList = std::vector<Token>;

// Tokens joined with their original spacing (no space after '(' or before ')').
std::string joinTokens(const TokenList& tokens);

// Shortest text that reads back to exactly the same double.
std::string formatScalar(double value);

}  // namespace sphdem
