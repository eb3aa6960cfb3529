#pragma once
// Particle sets to ParaView: one binary (appended, zlib-compressed) .vtp per set and write time
// through VTK's own XML writer, and a .pvd series per set with the physical times, so ParaView
// shows time correctly. 2D sets are written with z = 0. A run in parallel adds a .pvtp per set
// and time that joins the processes' pieces.

#include "particleSet/ParticleSet.H"

#include <filesystem>
#include <string>
#include <vector>

namespace sphdem
{

// Writes `set` to `file` (atomically: through "<file>.tmp"). `fields` empty means all fields.
template<int Dim>
void writeVTP(const ParticleSet<Dim>& set, const std::filesystem::path& file,
              const std::vector<std::string>& fields = {});

// The .pvtp of a set written in pieces by the processes of a run in parallel: one dataset for
// ParaView whose pieces are the files `pieces` (relative to the .pvtp), each written by writeVTP
// from the process's part of `set` (which gives the arrays, all processes having the same fields).
template<int Dim>
void writePVTP(const ParticleSet<Dim>& set, const std::filesystem::path& file, const std::vector<std::string>& pieces);

// VTK/<set>.pvd: the list of (time, file) of one set. Entries at or after the restart time are
// dropped when a run continues, so a restarted series has no duplicate or stale times.
class PVDSeries
{
public:
    PVDSeries(std::filesystem::path pvdFile, double restartTime);
    void add(double time, const std::string& relativeFile);
    const std::vector<std::pair<double, std::string>>& entries() const { return entries_; }

private:
    void write() const;
    std::filesystem::path file_;
    std::vector<std::pair<double, std::string>> entries_;
};

extern template void writeVTP<2>(const ParticleSet<2>&, const std::filesystem::path&, const std::vector<std::string>&);
extern template void writeVTP<3>(const ParticleSet<3>&, const std::filesystem::path&, const std::vector<std::string>&);
extern template void writePVTP<2>(const ParticleSet<2>&, const std::filesystem::path&, const std::vector<std::string>&);
extern template void writePVTP<3>(const ParticleSet<3>&, const std::filesystem::path&, const std::vector<std::string>&);

}  // namespace sphdem
