#pragma once
// The one error type of sphdem: a message that says where (file, line, entry) and what was expected.
// Programs catch it in main() and exit non-zero; nothing inside a library calls exit().

#include <stdexcept>
#include <string>

namespace sphdem
{

class FatalError : public std::runtime_error
{
public:
    // A message without a location (e.g. a numerical failure).
    explicit FatalError(const std::string& message);

    // A message about an input file; line <= 0 means the whole file.
    FatalError(const std::string& file, int line, const std::string& message);

    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& message() const { return message_; }

private:
    std::string file_;
    int line_ = 0;
    std::string message_;
};

// "file:line: " (or "file: " or "") for prefixing diagnostics.
std::string locationPrefix(const std::string& file, int line);

// Prints the error in the OpenFOAM-like layout used by every program and returns the exit code (1).
int reportFatalError(const std::exception& error);

// Non-fatal diagnostics go to stderr with a recognisable prefix, each message once per run.
void warning(const std::string& message);

}  // namespace sphdem
