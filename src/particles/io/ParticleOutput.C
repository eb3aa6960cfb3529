#include "ParticleOutput.H"

namespace sphdem
{

namespace fs = std::filesystem;

template<int Dim>
ParticleOutput<Dim>::ParticleOutput(fs::path caseDir, double restartTime)
    : caseDir_(std::move(caseDir)), restartTime_(restartTime)
{}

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
    {
        if (static_.count(set->name()) && series_.count(set->name())) continue;
        const std::string file = set->name() + "_" + std::to_string(index) + ".vtp";
        writeVTP(*set, caseDir_ / "VTK" / file);
        auto it = series_.find(set->name());
        if (it == series_.end())
            it = series_.emplace(set->name(), PVDSeries(caseDir_ / "VTK" / (set->name() + ".pvd"), restartTime_)).first;
        it->second.add(time, file);
    }
    return timeDir;
}

template class ParticleOutput<2>;
template class ParticleOutput<3>;

}  // namespace sphdem
