#include "fileOps.H"
#include "error/FatalError.H"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace sphdem
{

std::string readTextFile(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw FatalError(path.string(), 0, "cannot open file for reading");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

void writeFileAtomically(const fs::path& path, const std::function<void(std::ostream&)>& writer, bool binary)
{
    if (path.has_parent_path()) fs::create_directories(path.parent_path());
    const fs::path temporary = path.string() + ".tmp";
    {
        std::ofstream out(temporary, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
        if (!out) throw FatalError(temporary.string(), 0, "cannot open file for writing");
        writer(out);
        out.flush();
        if (!out) throw FatalError(temporary.string(), 0, "write failed (disk full?)");
    }
    fs::rename(temporary, path);
}

void replaceDirectory(const fs::path& temporary, const fs::path& final)
{
    if (fs::exists(final))
    {
        const fs::path old = final.string() + ".old";
        fs::remove_all(old);
        fs::rename(final, old);
        fs::rename(temporary, final);
        fs::remove_all(old);
    }
    else fs::rename(temporary, final);
}

std::string expandEnvironment(const std::string& text,
                              const std::function<bool(const std::string&, std::string&)>& extra)
{
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i)
    {
        if (text[i] != '$')
        {
            out += text[i];
            continue;
        }
        std::string name;
        std::size_t j = i + 1;
        if (j < text.size() && text[j] == '{')
        {
            const std::size_t close = text.find('}', j);
            if (close == std::string::npos) throw FatalError("'${' without '}' in \"" + text + "\"");
            name = text.substr(j + 1, close - j - 1);
            j = close + 1;
        }
        else
        {
            while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_'))
                name += text[j++];
        }
        std::string value;
        if (extra && extra(name, value)) out += value;
        else if (const char* env = std::getenv(name.c_str())) out += env;
        else throw FatalError("environment variable $" + name + " in \"" + text + "\" is not set");
        i = j - 1;
    }
    return out;
}

}  // namespace sphdem
