#pragma once
// A dictionary entry: a keyword (a plain word, or a quoted regular expression) with either a
// token stream (primitive entry) or a sub-dictionary.

#include "Token.H"

#include <memory>
#include <regex>
#include <string>

namespace sphdem
{

class Dictionary;

class Entry
{
public:
    Entry(std::string keyword, bool isPattern, TokenList tokens);
    Entry(std::string keyword, bool isPattern, std::unique_ptr<Dictionary> dict);
    Entry(const Entry& other);
    Entry(Entry&&) noexcept;
    Entry& operator=(Entry other) noexcept;
    ~Entry();

    const std::string& keyword() const { return keyword_; }
    bool isPattern() const { return isPattern_; }
    bool isDict() const { return dict_ != nullptr; }
    const TokenList& tokens() const { return tokens_; }
    TokenList& tokens() { return tokens_; }
    const Dictionary& dict() const { return *dict_; }
    Dictionary& dict() { return *dict_; }

    // Does this entry answer to `key`? (literal keyword, or a full match of its pattern)
    bool matches(const std::string& key) const;

    // Where it was read from (file, first line) and its byte span there, for in-place edits.
    std::string file;
    int line = 0;
    std::size_t begin = 0, end = 0;            // keyword start .. after ';' or '}'
    std::size_t valueBegin = 0, valueEnd = 0;  // primitive value tokens

private:
    std::string keyword_;
    bool isPattern_ = false;
    TokenList tokens_;
    std::unique_ptr<Dictionary> dict_;
    mutable std::shared_ptr<std::regex> regex_;
};

}  // namespace sphdem
