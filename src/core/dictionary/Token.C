#include "Token.H"

#include <charconv>

namespace sphdem
{

std::string formatScalar(double value)
{
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    std::string text(buffer, result.ptr);
    // Keep it a scalar when read back ("1" would become a label).
    if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
    return text;
}

static std::string quote(const std::string& s)
{
    std::string out = "\"";
    for (char c : s)
    {
        if (c == '"') out += '\\';
        out += c;
    }
    return out + '"';
}

std::string Token::toString() const
{
    switch (type)
    {
        case Type::Punctuation: return std::string(1, punctuation);
        case Type::Word: return text;
        case Type::String: return quote(text);
        case Type::Verbatim: return "#{" + text + "#}";
        case Type::Label: return text.empty() ? std::to_string(label) : text;
        case Type::Scalar: return text.empty() ? formatScalar(scalar) : text;
        case Type::Variable: return "$" + text;
        case Type::Directive: return "#" + text;
        case Type::EndOfFile: return "";
    }
    return "";
}

std::string Token::describe() const
{
    switch (type)
    {
        case Type::Punctuation: return std::string("'") + punctuation + "'";
        case Type::Word: return "word '" + text + "'";
        case Type::String: return "string " + quote(text);
        case Type::Verbatim: return "verbatim block";
        case Type::Label: return "integer " + toString();
        case Type::Scalar: return "number " + toString();
        case Type::Variable: return "variable $" + text;
        case Type::Directive: return "directive #" + text;
        case Type::EndOfFile: return "end of file";
    }
    return "?";
}

Token Token::punct(char c, int line)
{
    Token t;
    t.type = Type::Punctuation;
    t.punctuation = c;
    t.line = line;
    return t;
}

Token Token::word(const std::string& w, int line)
{
    Token t;
    t.type = Type::Word;
    t.text = w;
    t.line = line;
    return t;
}

std::string joinTokens(const TokenList& tokens)
{
    std::string out;
    for (std::size_t i = 0; i < tokens.size(); ++i)
    {
        const Token& t = tokens[i];
        if (i > 0)
        {
            const Token& prev = tokens[i - 1];
            const bool afterOpen = prev.isPunctuation('(') || prev.isPunctuation('[');
            const bool beforeClose = t.isPunctuation(')') || t.isPunctuation(']') || t.isPunctuation(';');
            if (!afterOpen && !beforeClose && t.spaceBefore) out += ' ';
        }
        out += t.toString();
    }
    return out;
}

}  // namespace sphdem
