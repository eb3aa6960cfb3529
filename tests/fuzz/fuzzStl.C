// libFuzzer target: the STL reader (VTK's, then sphdem's checks of closedness and orientation)
// and the inside/outside test on what it accepts. Any input may be refused, but only with a
// FatalError; a crash, a leak, undefined behaviour or another exception is a bug. (tests/fuzz/Allrun)

#include "error/FatalError.H"
#include "geometry/TriSurface.H"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

using namespace sphdem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    // VTK reads files only: one per fuzzing process, rewritten for each input.
    static const std::filesystem::path file =
        std::filesystem::temp_directory_path() / ("sphdem_fuzz_" + std::to_string(getpid()) + ".stl");
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    }
    try
    {
        const TriSurface surface(file, SurfaceTransform{});
        (void)surface.signedDistance(0.5 * (surface.lower() + surface.upper()));
    }
    catch (const FatalError&)
    {
    }
    return 0;
}
