// libFuzzer target: the dictionary parser and the typed reads on whatever it parsed. Any input
// may be refused, but only with a FatalError (an error message for the user); a crash, a hang,
// a leak, undefined behaviour or another exception is a bug. (tests/fuzz/Allrun)

#include "dictionary/Dictionary.H"
#include "error/FatalError.H"
#include "primitives/Vector.H"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

using namespace sphdem;

namespace
{

// Every typed read of every entry, as the models would try them.
void readAll(const Dictionary& dict, int depth)
{
    for (const Entry& e : dict.entries())
    {
        if (e.isDict())
        {
            if (depth < 64) readAll(e.dict(), depth + 1);
            continue;
        }
        const std::string& key = e.keyword();
        const auto attempt = [](const auto& read) {
            try
            {
                read();
            }
            catch (const FatalError&)
            {
            }
        };
        attempt([&] { dict.get<double>(key); });
        attempt([&] { dict.get<label>(key); });
        attempt([&] { dict.get<bool>(key); });
        attempt([&] { dict.get<std::string>(key); });
        attempt([&] { dict.get<Vector3>(key); });
        attempt([&] { dict.get<Vector2>(key); });
        attempt([&] { dict.get<std::vector<std::string>>(key); });
        attempt([&] { dict.get<std::vector<double>>(key); });
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    // #include reads other files: what they hold is not this input (and /dev/zero never ends).
    if (text.find("#include") != std::string::npos) return 0;
    try
    {
        const Dictionary dict = Dictionary::parse(text, "fuzz");
        readAll(dict, 0);
        (void)dict.toFileText();
    }
    catch (const FatalError&)
    {
    }
    return 0;
}
