#pragma once
// Everything a write time produces for a list of particle sets: the native time directory (all
// sets plus uniform/time, assembled under <time>.tmp and renamed when complete), then one .vtp
// per set in VTK/ and the VTK/<set>.pvd series.

#include "NativeFieldIO.H"
#include "VTKWriter.H"

#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace sphdem
{

template<int Dim>
class ParticleOutput
{
public:
    // Series entries at or after `restartTime` are dropped (a continued run rewrites them).
    ParticleOutput(std::filesystem::path caseDir, double restartTime);

    // A run in parallel: this process writes its pieces under its processor<N> (the `caseDir`
    // given above); the master also writes <case>/VTK/<set>_<index>.pvtp, which joins the pieces
    // of all `processors`, and the <case>/VTK/<set>.pvd series of those.
    void joinPieces(const std::filesystem::path& caseDir, int processors, bool master);

    // A set that never changes (fixed walls) goes to VTK only at the first write of the run; the
    // time directories keep it at every write, since a restart reads them.
    void markStatic(const std::string& set) { static_.insert(set); }

    // A run starts from a complete time directory, but a kill between its rename and the VTK files
    // may have left the series without it: this writes the start time's .vtp of each set whose
    // series lacks it (or its file), so that the series stays whole across restarts.
    void resume(double time, long index, const std::vector<const ParticleSet<Dim>*>& sets);

    // `extra(tmpDir)` adds further files to the time directory before it is renamed (e.g. the
    // time state). Returns the time directory.
    std::filesystem::path write(const std::string& timeName, double time, long index, StreamFormat format,
                                const std::vector<const ParticleSet<Dim>*>& sets,
                                const std::function<void(const std::filesystem::path&)>& extra = {});

private:
    PVDSeries& series(const std::string& set);
    void writeVTK(const ParticleSet<Dim>& set, double time, long index);

    std::filesystem::path caseDir_;
    double restartTime_;
    std::map<std::string, PVDSeries> series_;
    std::filesystem::path joinedDir_;  // <case>/VTK of a run in parallel (empty: not one)
    int processors_ = 0;
    std::map<std::string, PVDSeries> joinedSeries_;  // the master's
    std::set<std::string> static_;
};

extern template class ParticleOutput<2>;
extern template class ParticleOutput<3>;

}  // namespace sphdem
