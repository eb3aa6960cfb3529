#include "FatalError.H"

#include <iostream>
#include <mutex>
#include <set>

namespace sphdem
{

std::string locationPrefix(const std::string& file, int line)
{
    if (file.empty()) return "";
    if (line <= 0) return file + ": ";
    return file + ":" + std::to_string(line) + ": ";
}

FatalError::FatalError(const std::string& message)
    : std::runtime_error(message), message_(message)
{}

FatalError::FatalError(const std::string& file, int line, const std::string& message)
    : std::runtime_error(locationPrefix(file, line) + message), file_(file), line_(line), message_(message)
{}

int reportFatalError(const std::exception& error)
{
    std::cout.flush();
    std::cerr << "\n--> sphdem FATAL ERROR:\n    " << error.what() << "\n\nExiting (1)\n";
    return 1;
}

void warning(const std::string& message)
{
    // Once per program run: a dictionary read once per grain pair or per step (a misspelt
    // friction was warned five times) says it once.
    static std::mutex mutex;
    static std::set<std::string> said;
    const std::lock_guard<std::mutex> lock(mutex);
    if (said.insert(message).second) std::cerr << "--> sphdem Warning: " << message << '\n';
}

}  // namespace sphdem
