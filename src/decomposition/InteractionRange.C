#include "InteractionRange.H"
#include "CouplingSettings.H"
#include "case/CaseSettings.H"
#include "error/FatalError.H"
#include "particleSet/ParticleVolume.H"
#include "projection/IsphConstants.H"
#include "solver/DemSettings.H"

#include <algorithm>
#include <sstream>

namespace sphdem
{

double InteractionRange::widest() const
{
    return std::max({waterPairs, grainContact, coupling});
}

std::string InteractionRange::describe() const
{
    std::ostringstream os;
    const auto item = [&](const char* name, double r) {
        if (r > 0) os << (os.tellp() > 0 ? ", " : "") << name << ' ' << r << " m";
    };
    item("water pairs", waterPairs);
    item("grain contacts", grainContact);
    item("coupling", coupling);
    return os.str();
}

namespace
{
// The water's pair list reaches the support times the search skin (IsphSolver), the spacing as
// the solver takes it: recorded, or from the particles' volumes.
template<int Dim>
double waterReach(const std::filesystem::path& caseDir, const ParticleSet<Dim>& water)
{
    const double rho0 = water.spacing() > 0 ? 0
                                            : Dictionary::read(caseDir / "constant" / "transportProperties").get<double>("rho");
    return isph::searchSkin * readKernelSettings(caseDir).supportRatio() * latticeSpacing(water, rho0);
}

template<int Dim>
double largestDiameter(const ParticleSet<Dim>& grains, const std::string& timeDir)
{
    if (!grains.hasField("d"))
        throw FatalError(timeDir + "/" + grains.name(), 0, "grain set without its diameters 'd' (made by createParticles)");
    const auto& d = grains.template field<scalar>("d");
    return d.empty() ? 0 : *std::max_element(d.begin(), d.end());
}
}  // namespace

template<int Dim>
InteractionRange interactionRange(const std::filesystem::path& caseDir, const std::string& timeName,
                                  const std::vector<ParticleSet<Dim>>& sets)
{
    InteractionRange range;
    double largestGrain = 0;
    bool water = false;
    for (const auto& set : sets)
        if (set.kind() == ParticleKind::fluid && set.size() > 0)
        {
            water = true;
            range.waterPairs = std::max(range.waterPairs, waterReach(caseDir, set));
        }
        else if (set.kind() == ParticleKind::grain)
            largestGrain = std::max(largestGrain, largestDiameter(set, (caseDir / timeName).string()));
    if (largestGrain > 0)
    {
        range.grainContact = largestGrain * (1 + DemSettings<Dim>::read(caseDir).neighbourSkin);
        if (water) range.coupling = CouplingSettings::read(caseDir).couplingLengthRatio * largestGrain;
    }
    return range;
}

template InteractionRange interactionRange<2>(const std::filesystem::path&, const std::string&, const std::vector<ParticleSet<2>>&);
template InteractionRange interactionRange<3>(const std::filesystem::path&, const std::string&, const std::vector<ParticleSet<3>>&);

}  // namespace sphdem
