#pragma once
// Splits OpenFOAM dictionary text into tokens: comments (// and /* */), words with balanced
// parentheses (div(phi,U)), quoted strings, #{ verbatim #}, numbers, $variables and #directives.

#include "Token.H"

#include <string>

namespace sphdem
{

class Tokenizer
{
public:
    Tokenizer(const std::string& text, const std::string& fileName);

    Token next();
    // Look at the next token without consuming it.
    const Token& peek();

    const std::string& fileName() const { return fileName_; }
    const std::string& text() const { return text_; }
    int line() const { return line_; }
    std::size_t position() const { return pos_; }

private:
    Token lex();
    bool skipSpaceAndComments();  // returns whether anything was skipped
    void readWordInto(Token& t, bool allowSlash = false);
    void readString(Token& t);
    void readVerbatim(Token& t);
    void readNumberOrWord(Token& t);
    [[noreturn]] void fail(const std::string& message) const;

    const std::string& text_;
    std::string fileName_;
    std::size_t pos_ = 0;
    int line_ = 1;
    bool havePeeked_ = false;
    Token peeked_;
};

}  // namespace sphdem
