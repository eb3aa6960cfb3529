#include "ParticleOutput.H"

#include <algorithm>
#include <cmath>

namespace sphdem
{

namespace fs = std::filesystem;

template<int Dim>
ParticleOutput<Dim>::ParticleOutput(fs::path caseDir, double restartTime)
    : caseDir_(std::move(caseDir)), restartTime_(restartTime)
{}

template<int Dim>
void ParticleOutput<Dim>::joinPieces(const fs::path& caseDir, int processors, bool master)
{
    if (!master) return;
    joinedDir_ = caseDir / "VTK";
    processors_ = processors;
    fs::create_directories(joinedDir_);
}

template<int Dim>
fs::path ParticleOutput<Dim>::write(const std::string& timeName, double time, long index, StreamFormat format,
                                    const std::vector<const ParticleSet<Dim>*>& sets,
                                    const std::function<void(const fs::path&)>& extra)
{
    const fs::path timeDir = caseDir_ / timeName;
    writeTimeDirectory(timeDir, [&](const fs::path& tmp) {
        for (const ParticleSet<Dim>* set : sets) writeParticleSet(*set, tmp / set->name(), timeName + "/" + set->name(), format);
        if (extra) extra(tmp);
    });
    for (const ParticleSet<Dim>* set : sets)
        if (!static_.count(set->name()) || !series_.count(set->name())) writeVTK(*set, time, index);
    return timeDir;
}

template<int Dim>
void ParticleOutput<Dim>::resume(double time, long index, const std::vector<const ParticleSet<Dim>*>& sets)
{
    for (const ParticleSet<Dim>* set : sets)
    {
        const auto& entries = series(set->name()).entries();
        const bool whole = std::any_of(entries.begin(), entries.end(), [&](const auto& e) {
            return (static_.count(set->name()) || std::abs(e.first - time) <= 1e-12 * std::max(1.0, std::abs(time)))
                   && fs::exists(caseDir_ / "VTK" / e.second);
        });
        if (!whole) writeVTK(*set, time, index);
    }
}

template<int Dim>
PVDSeries& ParticleOutput<Dim>::series(const std::string& set)
{
    auto it = series_.find(set);
    if (it == series_.end()) it = series_.emplace(set, PVDSeries(caseDir_ / "VTK" / (set + ".pvd"), restartTime_)).first;
    return it->second;
}

template<int Dim>
void ParticleOutput<Dim>::writeVTK(const ParticleSet<Dim>& set, double time, long index)
{
    const std::string file = set.name() + "_" + std::to_string(index) + ".vtp";
    writeVTP(set, caseDir_ / "VTK" / file);
    series(set.name()).add(time, file);
    if (joinedDir_.empty()) return;
    std::vector<std::string> pieces;
    for (int p = 0; p < processors_; ++p) pieces.push_back("../processor" + std::to_string(p) + "/VTK/" + file);
    const std::string joined = set.name() + "_" + std::to_string(index) + ".pvtp";
    writePVTP(set, joinedDir_ / joined, pieces);
    auto it = joinedSeries_.find(set.name());
    if (it == joinedSeries_.end())
        it = joinedSeries_.emplace(set.name(), PVDSeries(joinedDir_ / (set.name() + ".pvd"), restartTime_)).first;
    it->second.add(time, joined);
}

template class ParticleOutput<2>;
template class ParticleOutput<3>;

}  // namespace sphdem
