#include "Entry.H"
#include "Dictionary.H"

namespace sphdem
{

Entry::Entry(std::string keyword, bool isPattern, TokenList tokens)
    : keyword_(std::move(keyword)), isPattern_(isPattern), tokens_(std::move(tokens))
{}

Entry::Entry(std::string keyword, bool isPattern, std::unique_ptr<Dictionary> dict)
    : keyword_(std::move(keyword)), isPattern_(isPattern), dict_(std::move(dict))
{}

Entry::Entry(const Entry& other)
    : file(other.file), line(other.line), begin(other.begin), end(other.end),
      valueBegin(other.valueBegin), valueEnd(other.valueEnd),
      keyword_(other.keyword_), isPattern_(other.isPattern_), tokens_(other.tokens_),
      dict_(other.dict_ ? std::make_unique<Dictionary>(*other.dict_) : nullptr), regex_(other.regex_)
{}

Entry::Entry(Entry&&) noexcept = default;
Entry& Entry::operator=(Entry other) noexcept
{
    std::swap(file, other.file);
    std::swap(line, other.line);
    std::swap(begin, other.begin);
    std::swap(end, other.end);
    std::swap(valueBegin, other.valueBegin);
    std::swap(valueEnd, other.valueEnd);
    std::swap(keyword_, other.keyword_);
    std::swap(isPattern_, other.isPattern_);
    std::swap(tokens_, other.tokens_);
    std::swap(dict_, other.dict_);
    std::swap(regex_, other.regex_);
    return *this;
}

Entry::~Entry() = default;

bool Entry::matches(const std::string& key) const
{
    if (key == keyword_) return true;
    if (!isPattern_) return false;
    if (!regex_)
    {
        try
        {
            regex_ = std::make_shared<std::regex>(keyword_, std::regex::extended);
        }
        catch (const std::regex_error&)
        {
            regex_ = std::make_shared<std::regex>("$^");  // an invalid pattern matches nothing
        }
    }
    return std::regex_match(key, *regex_);
}

}  // namespace sphdem
