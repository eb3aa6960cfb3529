#pragma once
// Small file-system helpers. Every file sphdem writes goes through writeFileAtomically(), so a run
// killed in the middle of a write never leaves a half-written file under the final name.

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>

namespace sphdem
{

namespace fs = std::filesystem;

// Whole file as a string; FatalError naming the file if it cannot be read.
std::string readTextFile(const fs::path& path);

// Writes through `writer` into "<path>.tmp", flushes, then renames onto `path`.
void writeFileAtomically(const fs::path& path, const std::function<void(std::ostream&)>& writer,
                         bool binary = false);

// Renames a finished temporary directory onto its final name, replacing an older one.
void replaceDirectory(const fs::path& temporary, const fs::path& final);

// Expands $VAR and ${VAR} from the environment; `extra` supplies names such as FOAM_CASE first.
std::string expandEnvironment(const std::string& text,
                              const std::function<bool(const std::string&, std::string&)>& extra = {});

}  // namespace sphdem
