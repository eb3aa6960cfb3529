#include "InteractionRange.H"
#include "CouplingSettings.H"
#include "case/CaseSettings.H"
#include "solver/DemSettings.H"

#include <algorithm>
#include <sstream>

namespace sphdem
{

double InteractionRange::widest() const
{
    return std::max({kernelSupport, grainContact, coupling});
}

std::string InteractionRange::describe() const
{
    std::ostringstream os;
    const auto item = [&](const char* name, double r) {
        if (r > 0) os << (os.tellp() > 0 ? ", " : "") << name << ' ' << r << " m";
    };
    item("kernel support", kernelSupport);
    item("grain contacts", grainContact);
    item("coupling", coupling);
    return os.str();
}

template<int Dim>
InteractionRange interactionRange(const std::filesystem::path& caseDir, const std::vector<ParticleSet<Dim>>& sets)
{
    InteractionRange range;
    double largestGrain = 0;
    bool water = false;
    for (const auto& set : sets)
        if (set.kind() == ParticleKind::fluid)
        {
            water = true;
            range.kernelSupport = std::max(range.kernelSupport, readKernelSettings(caseDir).supportRatio() * set.spacing());
        }
        else if (set.kind() == ParticleKind::grain && set.hasField("d"))
        {
            const auto& d = set.template field<scalar>("d");
            if (!d.empty()) largestGrain = std::max(largestGrain, *std::max_element(d.begin(), d.end()));
        }
    if (largestGrain > 0)
    {
        range.grainContact = largestGrain * (1 + DemSettings<Dim>::read(caseDir).neighbourSkin);
        if (water) range.coupling = CouplingSettings::read(caseDir).couplingLengthRatio * largestGrain;
    }
    return range;
}

template InteractionRange interactionRange<2>(const std::filesystem::path&, const std::vector<ParticleSet<2>>&);
template InteractionRange interactionRange<3>(const std::filesystem::path&, const std::vector<ParticleSet<3>>&);

}  // namespace sphdem
