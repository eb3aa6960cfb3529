#include "IsphSettings.H"
#include "dictionary/Dictionary.H"
#include "error/FatalError.H"
#include "runTimeSelection/RunTimeSelection.H"

namespace sphdem
{

namespace fs = std::filesystem;

template<int Dim>
IsphSettings<Dim> IsphSettings<Dim>::read(const fs::path& caseDir)
{
    IsphSettings s;
    const Dictionary transport = Dictionary::read(caseDir / "constant" / "transportProperties");
    s.rho0 = transport.getChecked<double>("rho", [](double v) { return v > 0; }, "a density > 0 (kg/m^3)");
    s.nu = transport.getChecked<double>("nu", [](double v) { return v >= 0; }, "a kinematic viscosity >= 0 (m^2/s)");
    s.gravity = readGravity<Dim>(caseDir);
    s.kernel = readKernelSettings(caseDir);
    const Dictionary fvSolution = Dictionary::read(caseDir / "system" / "fvSolution");
    if (const Dictionary* isph = fvSolution.findDict("ISPH"))
    {
        s.densityRelaxation = isph->getCheckedOrDefault<double>("densityRelaxation", s.densityRelaxation,
                                                                [](double a) { return a >= 0 && a <= 1; }, "a coefficient in [0, 1]");
        s.freeSurfaceThreshold = isph->getCheckedOrDefault<double>("freeSurfaceThreshold", s.freeSurfaceThreshold,
                                                                   [](double b) { return b > 0.5 && b < 1; }, "a fraction in (0.5, 1)");
        s.wall = selectNamedOrDefault<WallCondition>(*isph, "wallCondition",
                                                     {{"noSlip", WallCondition::noSlip}, {"slip", WallCondition::slip}},
                                                     "wallCondition", WallCondition::noSlip);
        s.pressureGradient = selectNamedOrDefault<PressureGradient>(
            *isph, "pressureGradient", {{"conservative", PressureGradient::conservative}, {"corrected", PressureGradient::corrected}},
            "pressureGradient", PressureGradient::conservative);
        s.shiftingCoefficient = isph->getCheckedOrDefault<double>("shiftingCoefficient", s.shiftingCoefficient,
                                                                  [](double a) { return a >= 0 && a <= 10; }, "a coefficient in [0, 10] (0: no shifting)");
        s.maxWaveCourant = isph->getCheckedOrDefault<double>("maxWaveCo", defaultMaxWaveCourant(s.pressureGradient), [](double c) { return c > 0 && c <= 1; },
                                                             "a Courant number in (0, 1] (flow plus surface-wave speed)");
        isph->warnUnknownKeys({"densityRelaxation", "freeSurfaceThreshold", "wallCondition", "shiftingCoefficient", "pressureGradient",
                               "maxWaveCo"});
    }
    const fs::path domainFile = caseDir / "constant" / "domainProperties";
    if (fs::exists(domainFile))
    {
        const Dictionary d = Dictionary::read(domainFile);
        Domain<Dim> domain;
        domain.lower = d.get<Vector<Dim>>("min");
        domain.upper = d.get<Vector<Dim>>("max");
        if (!((domain.upper - domain.lower).array() > 0).all())
            throw FatalError(domainFile.string(), d.find("max")->line, "entry 'max': expected max > min in every direction");
        const char* names[] = {"x", "y", "z"};
        for (const std::string& p : d.get<std::vector<std::string>>("periodic"))
        {
            int k = -1;
            for (int c = 0; c < Dim; ++c)
                if (p == names[c]) k = c;
            if (k < 0) unknownSelection("direction", p, std::vector<std::string>(names, names + Dim), domainFile.string(), d.find("periodic")->line, "entry 'periodic'");
            domain.periodic[std::size_t(k)] = true;
        }
        s.periodicDomain = domain;
        if (d.found("meanPressureGradient"))
        {
            s.meanPressureGradient = d.get<Vector<Dim>>("meanPressureGradient");
            for (int k = 0; k < Dim; ++k)
                if (s.meanPressureGradient[k] != 0 && !domain.periodic[std::size_t(k)])
                    throw FatalError(domainFile.string(), d.find("meanPressureGradient")->line,
                                     std::string("entry 'meanPressureGradient': a mean gradient along ") + names[k]
                                     + ", which is not periodic; it can only drive a flow along periodic directions");
        }
        d.warnUnknownKeys({"FoamFile", "min", "max", "periodic", "meanPressureGradient"});
    }
    return s;
}

template struct IsphSettings<2>;
template struct IsphSettings<3>;

}  // namespace sphdem
