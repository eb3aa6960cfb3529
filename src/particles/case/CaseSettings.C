#include "CaseSettings.H"
#include "dictionary/Dictionary.H"
#include "error/FatalError.H"

namespace sphdem
{

namespace fs = std::filesystem;

template<int Dim>
Vector<Dim> readGravity(const fs::path& caseDir)
{
    const fs::path file = caseDir / "constant" / "g";
    if (!fs::exists(file))
        throw FatalError(file.string(), 0, "file not found: every case states its gravity here (value (0 -9.81 0); "
                                           "value (0 0 0) for none)");
    const Dictionary d = Dictionary::read(file);
    const Vector3 g = d.get<Vector3>("value");
    if (Dim == 2 && g.z() != 0)
        throw FatalError(file.string(), d.find("value")->line,
                         "entry 'value': a 2D case needs gravity in the x-y plane (z component 0), found "
                             + joinTokens(d.find("value")->tokens()));
    return g.head<Dim>();
}

KernelSettings readKernelSettings(const fs::path& caseDir)
{
    KernelSettings k;
    const fs::path file = caseDir / "system" / "sphSchemes";
    if (!fs::exists(file)) return k;
    const Dictionary d = Dictionary::read(file);
    d.warnUnknownKeys({"FoamFile", "kernel", "smoothingLengthRatio"});
    if (d.found("kernel")) k.kernel = readKernelType(d, "kernel");
    k.smoothingLengthRatio = d.getCheckedOrDefault<double>(
        "smoothingLengthRatio", k.smoothingLengthRatio, [](double r) { return r >= 0.8 && r <= 3; },
        "a ratio h/spacing between 0.8 and 3");
    return k;
}

template Vector<2> readGravity<2>(const fs::path&);
template Vector<3> readGravity<3>(const fs::path&);

}  // namespace sphdem
