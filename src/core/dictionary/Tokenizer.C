#include "Tokenizer.H"
#include "error/FatalError.H"

#include <cctype>
#include <charconv>
#include <cstdlib>

namespace sphdem
{

namespace
{
// OpenFOAM's word::valid(), except that square brackets end a word so that dimension
// sets written without spaces ([m^2 s^-1]) still split into tokens.
bool isWordChar(char c)
{
    return !std::isspace(static_cast<unsigned char>(c)) && c != '"' && c != '\'' && c != '/' && c != ';'
        && c != '{' && c != '}' && c != '[' && c != ']';
}

bool isNumberChar(char c)
{
    return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' || c == '+'
        || c == '-';
}

bool isPunctuationChar(char c)
{
    switch (c)
    {
        case ';': case '(': case ')': case '[': case ']': case '{': case '}':
        case ',': case ':': case '=': case '+': case '*': case '/':
            return true;
        default:
            return false;
    }
}
}  // namespace

Tokenizer::Tokenizer(const std::string& text, const std::string& fileName)
    : text_(text), fileName_(fileName)
{}

void Tokenizer::fail(const std::string& message) const
{
    throw FatalError(fileName_, line_, message);
}

bool Tokenizer::skipSpaceAndComments()
{
    const std::size_t start = pos_;
    while (pos_ < text_.size())
    {
        const char c = text_[pos_];
        if (c == '\n') { ++line_; ++pos_; }
        else if (std::isspace(static_cast<unsigned char>(c))) { ++pos_; }
        else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/')
        {
            while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
        }
        else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*')
        {
            const int startLine = line_;
            pos_ += 2;
            while (pos_ + 1 < text_.size() && !(text_[pos_] == '*' && text_[pos_ + 1] == '/'))
            {
                if (text_[pos_] == '\n') ++line_;
                ++pos_;
            }
            if (pos_ + 1 >= text_.size())
                throw FatalError(fileName_, startLine, "comment '/*' is not closed by '*/'");
            pos_ += 2;
        }
        else break;
    }
    return pos_ > start;
}

const Token& Tokenizer::peek()
{
    if (!havePeeked_)
    {
        peeked_ = lex();
        havePeeked_ = true;
    }
    return peeked_;
}

Token Tokenizer::next()
{
    if (havePeeked_)
    {
        havePeeked_ = false;
        return peeked_;
    }
    return lex();
}

Token Tokenizer::lex()
{
    Token t;
    t.spaceBefore = skipSpaceAndComments() || pos_ == 0;
    t.line = line_;
    t.begin = pos_;
    if (pos_ >= text_.size())
    {
        t.type = Token::Type::EndOfFile;
        t.end = pos_;
        return t;
    }
    const char c = text_[pos_];
    const char n = pos_ + 1 < text_.size() ? text_[pos_ + 1] : '\0';

    if (c == '"') readString(t);
    else if (c == '#' && n == '{') readVerbatim(t);
    else if (c == '#')
    {
        ++pos_;
        readWordInto(t);
        if (t.text.empty()) fail("'#' must be followed by a directive name");
        t.type = Token::Type::Directive;
    }
    else if (c == '$')
    {
        ++pos_;
        if (pos_ < text_.size() && text_[pos_] == '{')
        {
            const std::size_t close = text_.find('}', pos_);
            if (close == std::string::npos) fail("'${' is not closed by '}'");
            t.text = text_.substr(pos_ + 1, close - pos_ - 1);
            pos_ = close + 1;
        }
        else readWordInto(t, true);
        if (t.text.empty()) fail("'$' must be followed by a variable name");
        t.type = Token::Type::Variable;
    }
    else if (std::isdigit(static_cast<unsigned char>(c)) || ((c == '-' || c == '.') && (std::isdigit(static_cast<unsigned char>(n)) || n == '.')))
        readNumberOrWord(t);
    else if (c == '-' && !isWordChar(n))
    {
        t.type = Token::Type::Punctuation;
        t.punctuation = c;
        ++pos_;
    }
    else if (isPunctuationChar(c))
    {
        t.type = Token::Type::Punctuation;
        t.punctuation = c;
        ++pos_;
    }
    else if (c == '\'')
        fail("unexpected quote character \"'\" (strings use double quotes)");
    else
    {
        readWordInto(t);
        t.type = Token::Type::Word;
    }
    t.end = pos_;
    return t;
}

void Tokenizer::readWordInto(Token& t, bool allowSlash)
{
    // Parentheses inside a word must balance (div(phi,U)); an unmatched ')' ends the word.
    // Variable names may hold '/' as scope separator ($../a, $a/b).
    int depth = 0;
    while (pos_ < text_.size() && (isWordChar(text_[pos_]) || (allowSlash && text_[pos_] == '/')))
    {
        const char c = text_[pos_];
        if (c == '(') ++depth;
        else if (c == ')')
        {
            if (depth == 0) break;
            --depth;
        }
        t.text += c;
        ++pos_;
    }
}

void Tokenizer::readString(Token& t)
{
    const int startLine = line_;
    ++pos_;
    while (pos_ < text_.size() && text_[pos_] != '"')
    {
        char c = text_[pos_];
        if (c == '\\' && pos_ + 1 < text_.size())
        {
            const char e = text_[pos_ + 1];
            if (e == '"') { t.text += '"'; pos_ += 2; continue; }
            if (e == '\n') { ++line_; pos_ += 2; continue; }  // line continuation
        }
        if (c == '\n') ++line_;
        t.text += c;
        ++pos_;
    }
    if (pos_ >= text_.size()) throw FatalError(fileName_, startLine, "string is not closed by '\"'");
    ++pos_;
    t.type = Token::Type::String;
}

void Tokenizer::readVerbatim(Token& t)
{
    const int startLine = line_;
    const std::size_t close = text_.find("#}", pos_ + 2);
    if (close == std::string::npos) throw FatalError(fileName_, startLine, "verbatim block '#{' is not closed by '#}'");
    t.text = text_.substr(pos_ + 2, close - pos_ - 2);
    for (char c : t.text)
        if (c == '\n') ++line_;
    pos_ = close + 2;
    t.type = Token::Type::Verbatim;
}

void Tokenizer::readNumberOrWord(Token& t)
{
    const std::size_t start = pos_;
    while (pos_ < text_.size() && isNumberChar(text_[pos_])) ++pos_;
    // Letters straight after the digits make it a word (2D, 0.orig, 3rdOrder).
    if (pos_ < text_.size() && (std::isalpha(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_'))
    {
        pos_ = start;
        readWordInto(t);
        t.type = Token::Type::Word;
        return;
    }
    t.text = text_.substr(start, pos_ - start);
    const char* first = t.text.data();
    const char* last = first + t.text.size();
    const char* labelFirst = (*first == '+') ? first + 1 : first;
    std::int64_t label = 0;
    auto asLabel = std::from_chars(labelFirst, last, label);
    if (asLabel.ec == std::errc() && asLabel.ptr == last)
    {
        t.type = Token::Type::Label;
        t.label = label;
        return;
    }
    double value = 0;
    auto asScalar = std::from_chars(labelFirst, last, value);
    if (asScalar.ec == std::errc() && asScalar.ptr == last)
    {
        t.type = Token::Type::Scalar;
        t.scalar = value;
        return;
    }
    fail("'" + t.text + "' is not a valid number");
}

}  // namespace sphdem
