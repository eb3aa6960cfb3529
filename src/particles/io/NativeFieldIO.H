#pragma once
// The native restart format: <time>/<set>/<field> in OpenFOAM field-file layout (FoamFile header,
// then "N ( ... )"), ascii or binary as controlDict's writeFormat says. Ascii numbers use the
// shortest text that reads back to the same double, so both formats restart bit-exactly.
// A time directory is assembled under "<time>.tmp" and renamed when complete: a run killed
// while writing never leaves a half-written time.

#include "particleSet/ParticleSet.H"
#include "time/Time.H"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace sphdem
{

enum class StreamFormat { ascii, binary };

// The format controlDict's writeFormat asks for.
inline StreamFormat streamFormat(Time::WriteFormat format)
{
    return format == Time::WriteFormat::binary ? StreamFormat::binary : StreamFormat::ascii;
}

// One field file. `location` is the header's location entry ("0.1/water").
template<int Dim>
void writeField(const ParticleSet<Dim>& set, const std::string& field, const std::filesystem::path& file,
                const std::string& location, StreamFormat format);

// Every field of a set plus <set>/setProperties (kind, size, next id, field list).
template<int Dim>
void writeParticleSet(const ParticleSet<Dim>& set, const std::filesystem::path& setDir, const std::string& location,
                      StreamFormat format);

// Reads a set written by writeParticleSet; errors name the file and what is wrong.
template<int Dim>
ParticleSet<Dim> readParticleSet(const std::filesystem::path& setDir, const std::string& name);

// Every particle set of a time directory, sorted by name.
template<int Dim>
std::vector<ParticleSet<Dim>> readTimeDirectory(const std::filesystem::path& timeDir);

// The dimension of the sets in a time directory; FatalError if it is missing or holds none.
int timeDirectoryDimension(const std::filesystem::path& timeDir);

// Writes a complete time directory atomically: `fill(tmpDir)` writes the contents.
void writeTimeDirectory(const std::filesystem::path& timeDir,
                        const std::function<void(const std::filesystem::path&)>& fill);

extern template void writeField<2>(const ParticleSet<2>&, const std::string&, const std::filesystem::path&, const std::string&, StreamFormat);
extern template void writeField<3>(const ParticleSet<3>&, const std::string&, const std::filesystem::path&, const std::string&, StreamFormat);
extern template void writeParticleSet<2>(const ParticleSet<2>&, const std::filesystem::path&, const std::string&, StreamFormat);
extern template void writeParticleSet<3>(const ParticleSet<3>&, const std::filesystem::path&, const std::string&, StreamFormat);
extern template ParticleSet<2> readParticleSet<2>(const std::filesystem::path&, const std::string&);
extern template ParticleSet<3> readParticleSet<3>(const std::filesystem::path&, const std::string&);
extern template std::vector<ParticleSet<2>> readTimeDirectory<2>(const std::filesystem::path&);
extern template std::vector<ParticleSet<3>> readTimeDirectory<3>(const std::filesystem::path&);

}  // namespace sphdem
