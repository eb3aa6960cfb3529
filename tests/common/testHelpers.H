#pragma once
// Helpers shared by the tests: the message of an expected error, and a scratch directory.

#include "error/FatalError.H"

#include <filesystem>
#include <functional>
#include <string>
#include <unistd.h>

namespace sphdem::test
{

// The message of the FatalError that `f` throws ("" if it throws none).
inline std::string errorOf(const std::function<void()>& f)
{
    try
    {
        f();
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "";
}

// A fresh, empty directory under the system temporary folder, unique per process.
inline std::filesystem::path scratchDirectory(const std::string& name)
{
    const auto dir = std::filesystem::temp_directory_path() / ("sphdem_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace sphdem::test
