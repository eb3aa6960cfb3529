#pragma once
// Reads typed values from a primitive entry's tokens. OpenFOAM forms are accepted: an optional
// leading dimension set ([0 2 -1 0 0 0 0]) before numbers, lists as (a b c), N(a b c) and N{a},
// switches yes/no/on/off/true/false.

#include "Token.H"
#include "primitives/Vector.H"

#include <string>
#include <type_traits>
#include <vector>

namespace sphdem
{

class ValueReader
{
public:
    // `context` names the entry for messages ("system/controlDict: entry 'endTime'").
    ValueReader(const TokenList& tokens, std::string file, int line, std::string context);

    template<class T> T read();
    bool atEnd() const { return pos_ >= tokens_.size(); }
    const Token& peek() const;
    const Token& next();
    // Skips an OpenFOAM dimension set if one comes next; returns whether it did.
    bool skipDimensions();
    void expectPunctuation(char c);
    void expectEnd();
    [[noreturn]] void fail(const std::string& message) const;

    scalar readScalar();
    label readLabel();
    bool readSwitch();
    std::string readWord();   // a word or a quoted string
    template<int Dim> Vector<Dim> readVector();
    template<class T> std::vector<T> readList();

private:
    const TokenList& tokens_;
    std::size_t pos_ = 0;
    std::string file_;
    int line_;
    std::string context_;
};

// Is this word an OpenFOAM switch, and which value?
bool parseSwitch(const std::string& word, bool& value);

// Value -> tokens, for Dictionary::set and writers.
TokenList toTokens(scalar value);
TokenList toTokens(label value);
TokenList toTokens(int value);
TokenList toTokens(bool value);
TokenList toTokens(const std::string& word);
TokenList toTokens(const char* word);
template<int Dim> TokenList toTokens(const Vector<Dim>& v)
{
    TokenList t{Token::punct('(')};
    for (int i = 0; i < Dim; ++i)
    {
        TokenList c = toTokens(v[i]);
        t.insert(t.end(), c.begin(), c.end());
    }
    t.push_back(Token::punct(')'));
    return t;
}
// A list ( v0 v1 ... ) of any of the above.
template<class T> TokenList toTokens(const std::vector<T>& values)
{
    TokenList t{Token::punct('(')};
    for (const T& v : values)
    {
        TokenList c = toTokens(v);
        t.insert(t.end(), c.begin(), c.end());
    }
    t.push_back(Token::punct(')'));
    return t;
}

// ---------------------------------------------------------------- templates

template<int Dim>
Vector<Dim> ValueReader::readVector()
{
    skipDimensions();
    Vector<Dim> v;
    expectPunctuation('(');
    for (int i = 0; i < Dim; ++i)
    {
        if (peek().isPunctuation(')'))
            fail("expected a vector of " + std::to_string(Dim) + " components, found only " + std::to_string(i));
        v[i] = readScalar();
    }
    if (!peek().isPunctuation(')'))
        fail("expected a vector of " + std::to_string(Dim) + " components, found more");
    next();
    return v;
}

template<class T>
std::vector<T> ValueReader::readList()
{
    std::vector<T> list;
    long expectedSize = -1;
    if (peek().type == Token::Type::Label)
    {
        expectedSize = long(next().label);
        if (expectedSize < 0) fail("list size must not be negative");
        if (peek().isPunctuation('{'))  // N{value}: N copies of one value
        {
            next();
            const T value = read<T>();
            expectPunctuation('}');
            return std::vector<T>(std::size_t(expectedSize), value);
        }
    }
    expectPunctuation('(');
    while (!peek().isPunctuation(')'))
    {
        if (atEnd()) fail("list is not closed by ')'");
        list.push_back(read<T>());
    }
    next();
    if (expectedSize >= 0 && long(list.size()) != expectedSize)
        fail("list announced " + std::to_string(expectedSize) + " elements but holds " + std::to_string(list.size()));
    return list;
}

template<class> struct isStdVector : std::false_type {};
template<class T> struct isStdVector<std::vector<T>> : std::true_type {};
template<class> struct isEigenVector : std::false_type {};
template<int D> struct isEigenVector<Vector<D>> : std::true_type {};

template<class T>
T ValueReader::read()
{
    if constexpr (std::is_same_v<T, bool>) return readSwitch();
    else if constexpr (std::is_integral_v<T>) return T(readLabel());
    else if constexpr (std::is_floating_point_v<T>) return T(readScalar());
    else if constexpr (std::is_same_v<T, std::string>) return readWord();
    else if constexpr (isEigenVector<T>::value) return readVector<T::RowsAtCompileTime>();
    else if constexpr (isStdVector<T>::value) return readList<typename T::value_type>();
    else static_assert(sizeof(T) == 0, "ValueReader cannot read this type");
}

}  // namespace sphdem
