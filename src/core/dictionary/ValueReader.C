#include "ValueReader.H"
#include "error/FatalError.H"

#include <cmath>

namespace sphdem
{

ValueReader::ValueReader(const TokenList& tokens, std::string file, int line, std::string context)
    : tokens_(tokens), file_(std::move(file)), line_(line), context_(std::move(context))
{}

void ValueReader::fail(const std::string& message) const
{
    const int line = pos_ < tokens_.size() && tokens_[pos_].line > 0 ? tokens_[pos_].line : line_;
    throw FatalError(file_, line, context_ + ": " + message);
}

const Token& ValueReader::peek() const
{
    static const Token endToken;
    return pos_ < tokens_.size() ? tokens_[pos_] : endToken;
}

const Token& ValueReader::next()
{
    if (atEnd()) fail("unexpected end of the value");
    return tokens_[pos_++];
}

bool ValueReader::skipDimensions()
{
    // Old style "nu nu [0 2 -1 0 0 0 0] 1e-6": a name word before the dimension set.
    if (pos_ + 1 < tokens_.size() && tokens_[pos_].type == Token::Type::Word && tokens_[pos_ + 1].isPunctuation('['))
        ++pos_;
    if (!peek().isPunctuation('[')) return false;
    while (!atEnd() && !peek().isPunctuation(']')) ++pos_;
    if (atEnd()) fail("dimension set '[' is not closed by ']'");
    ++pos_;
    return true;
}

void ValueReader::expectPunctuation(char c)
{
    if (!peek().isPunctuation(c)) fail(std::string("expected '") + c + "', found " + peek().describe());
    ++pos_;
}

void ValueReader::expectEnd()
{
    if (atEnd()) return;
    // Tokens from a later line than the entry's: its ';' is most likely lost, so name its line.
    const Token& t = peek();
    if (line_ > 0 && t.line > line_)
        throw FatalError(file_, line_, context_ + ": unexpected " + t.describe() + " on line " + std::to_string(t.line)
                                           + " after the value (missing ';'?)");
    fail("unexpected " + t.describe() + " after the value");
}

scalar ValueReader::readScalar()
{
    skipDimensions();
    const Token& t = peek();
    if (!t.isNumber()) fail("expected a number, found " + t.describe());
    ++pos_;
    if (!std::isfinite(t.number())) fail("expected a finite number, found " + t.toString());
    return t.number();
}

label ValueReader::readLabel()
{
    const Token& t = peek();
    if (t.type == Token::Type::Scalar && t.scalar == std::floor(t.scalar) && std::abs(t.scalar) < 9e15)
    {
        ++pos_;
        return label(t.scalar);
    }
    if (t.type != Token::Type::Label) fail("expected an integer, found " + t.describe());
    ++pos_;
    return t.label;
}

bool parseSwitch(const std::string& word, bool& value)
{
    static const char* yes[] = {"yes", "on", "true", "y", "t"};
    static const char* no[] = {"no", "off", "false", "n", "f", "none"};
    for (const char* w : yes)
        if (word == w) return value = true, true;
    for (const char* w : no)
        if (word == w) return value = false, true;
    return false;
}

bool ValueReader::readSwitch()
{
    const Token& t = peek();
    bool value = false;
    if (t.type == Token::Type::Label && (t.label == 0 || t.label == 1))
    {
        ++pos_;
        return t.label == 1;
    }
    if (t.type != Token::Type::Word || !parseSwitch(t.text, value))
        fail("expected a switch (yes/no, on/off, true/false), found " + t.describe());
    ++pos_;
    return value;
}

std::string ValueReader::readWord()
{
    const Token& t = peek();
    if (!t.isWordOrString()) fail("expected a word, found " + t.describe());
    ++pos_;
    return t.text;
}

TokenList toTokens(scalar value)
{
    Token t;
    t.type = Token::Type::Scalar;
    t.scalar = value;
    return {t};
}

TokenList toTokens(label value)
{
    Token t;
    t.type = Token::Type::Label;
    t.label = value;
    return {t};
}

TokenList toTokens(int value) { return toTokens(label(value)); }
TokenList toTokens(bool value) { return {Token::word(value ? "true" : "false")}; }
TokenList toTokens(const std::string& word) { return {Token::word(word)}; }
TokenList toTokens(const char* word) { return {Token::word(word)}; }

}  // namespace sphdem
