#include "CouplingSettings.H"

#include "error/FatalError.H"
#include "runTimeSelection/RunTimeSelection.H"

namespace sphdem
{

CouplingSettings CouplingSettings::read(const std::filesystem::path& caseDir)
{
    return parse(Dictionary::read(caseDir / "constant" / "couplingProperties"));
}

CouplingSettings CouplingSettings::parse(Dictionary dict)
{
    CouplingSettings s;
    dict.warnUnknownKeys({"FoamFile", "dragModel", "couplingLength", "minPorosity", "coupling", "forces"});
    dict.get<std::string>("dragModel");  // required: the selection itself is made with the water's properties
    s.couplingLengthRatio = dict.getCheckedOrDefault<double>("couplingLength", s.couplingLengthRatio, [](double v) { return v >= 2; },
                                                             "a coupling length >= 2 grain diameters (a kernel must hold tens of grains)");
    s.minPorosity = dict.getCheckedOrDefault<double>("minPorosity", s.minPorosity, [](double v) { return v > 0 && v < 1; },
                                                     "a porosity floor in (0, 1)");
    s.twoWay = selectNamedOrDefault<bool>(dict, "coupling", {{"twoWay", true}, {"oneWay", false}}, "coupling", true);
    if (const Dictionary* forces = dict.findDict("forces"))
    {
        forces->warnUnknownKeys({"pressureGradient", "buoyancy"});
        s.pressureGradientForce = forces->getOrDefault<bool>("pressureGradient", true);
        s.archimedesBuoyancy = forces->getOrDefault<bool>("buoyancy", false);
        if (s.pressureGradientForce && s.archimedesBuoyancy)
        {
            const Entry* e = forces->find("buoyancy");
            throw FatalError(e->file, e->line,
                             "forces: buoyancy and pressureGradient are both on, which counts the buoyancy twice "
                             "(-V_s grad p already holds rho_f g V_s in still water); switch one off");
        }
    }
    s.dict = std::move(dict);
    return s;
}

}  // namespace sphdem
