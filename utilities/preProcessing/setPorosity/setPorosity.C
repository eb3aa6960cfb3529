// setPorosity: where a case's fixed porous structures are (system/setPorosityDict, in the manner
// of OpenFOAM's setFields): a default porosity and grain size, then regions (box, cylinder,
// sphere, closed STL, ...) with their own. Writes the static field constant/porosityField that
// isphDem samples every step, and sets the water particles of the start time: porosity, d50, and
// the mass eps rho V0 of the water they carry, so that a particle made on the lattice inside the
// medium stands for the volume V0 of water and rock (apparent density eps rho); from then on
// every particle keeps its mass (see doc/porousFlow.md). Everything is checked before anything
// is written.

#include "PorousMedium.H"
#include "dictionary/Dictionary.H"
#include "error/FatalError.H"
#include "field/PorosityRegions.H"
#include "fileOps/fileOps.H"
#include "global/ArgList.H"
#include "io/NativeFieldIO.H"
#include "particleSet/ParticleVolume.H"
#include "profiling/PhaseTimers.H"
#include "time/Time.H"

#include <chrono>
#include <iostream>

using namespace sphdem;
namespace fs = std::filesystem;

namespace
{

// The sets of the start time, the water set among them and the box around everything.
template<int Dim>
struct StartSets
{
    std::vector<ParticleSet<Dim>> sets;
    ParticleSet<Dim>* water = nullptr;
    BoundBox<Dim> box;
};

template<int Dim>
void readStartSets(const Time& time, StartSets<Dim>& start)
{
    start.sets = readTimeDirectory<Dim>(time.timePath());
    for (auto& s : start.sets)
    {
        if (s.kind() == ParticleKind::fluid) start.water = &s;
        for (const auto& x : s.position()) start.box.add({x, x});
    }
    if (!start.water) throw FatalError(time.timePath().string(), 0, "holds no water set: run createParticles first");
}

// The grid of the porosity and d50 around everything (2 spacings beyond), sampled from the regions.
template<int Dim>
PorosityField<Dim> sampleGrid(const PorosityRegions<Dim>& regions, const Dictionary& dict, const BoundBox<Dim>& box,
                              double spacing, PhaseTimers& timers)
{
    PorosityField<Dim> field;
    field.defaultPorosity = regions.defaultPorosity();
    field.defaultD50 = regions.defaultD50();
    field.spacing = spacing;
    field.origin = box.min.array() - 2 * spacing;
    std::size_t total = 1;
    for (int k = 0; k < Dim; ++k)
        total *= std::size_t(field.points[k] = long(std::ceil((box.max[k] - box.min[k]) / spacing)) + 5);
    if (total > 50000000)
        throw FatalError(dict.file(), dict.line(), "the porosity grid would have " + std::to_string(total)
                         + " points: set a larger gridSpacing");
    field.porosity.resize(total);
    field.d50.resize(total);
    PhaseTimers::Scope sampling(timers, timers.phase("porosity grid"));
#pragma omp parallel for schedule(static)
    for (std::size_t p = 0; p < total; ++p)
    {
        Vector<Dim> x;
        std::size_t rest = p;
        for (int k = 0; k < Dim; ++k)
        {
            x[k] = field.origin[k] + double(rest % std::size_t(field.points[k])) * spacing;
            rest /= std::size_t(field.points[k]);
        }
        regions.at(x, field.porosity[p], field.d50[p]);
    }
    return field;
}

// The water particles' porosity and d50 from the grid at their positions, as the solver will see
// them, and the pore water each carries on its lattice volume V0. Prints what it found.
template<int Dim>
void setWater(ParticleSet<Dim>& water, const PorosityField<Dim>& field, double rho, double V0)
{
    auto& eps = water.template addField<scalar>("porosity", 1.0);
    auto& d50 = water.template addField<scalar>("d50");
    auto& m = water.template field<scalar>("mass");
    std::size_t porous = 0;
    double lowest = 1;
    for (std::size_t i = 0; i < water.size(); ++i)
    {
        field.at(water.position()[i], eps[i], d50[i]);
        m[i] = poreWaterMass(V0, eps[i], rho);
        if (eps[i] < 1) ++porous, lowest = std::min(lowest, eps[i]);
    }
    std::cout << porous << " of " << water.size() << " water particles in porous zones, lowest porosity " << lowest
              << "; particle volume " << V0 << " m^" << Dim << ", water mass eps rho V0\n";
}

template<int Dim>
void run(const ArgList& args, const Dictionary& dict, const Time& time, PhaseTimers& timers)
{
    const fs::path caseDir = args.caseDir();
    const PorosityRegions<Dim> regions(dict, caseDir);
    const double rho = Dictionary::read(caseDir / "constant" / "transportProperties").get<double>("rho");
    StartSets<Dim> start;
    readStartSets(time, start);
    ParticleSet<Dim>& water = *start.water;
    // The lattice volume of a water particle, whatever porosity an earlier run gave it.
    const auto& mass = water.template field<scalar>("mass");
    const double oldEps = water.hasField("porosity") ? water.template field<scalar>("porosity")[0] : 1.0;
    const double V0 = particleVolume(mass[0], oldEps, rho);
    const double spacing = dict.getCheckedOrDefault<double>("gridSpacing", 0.5 * std::pow(V0, 1.0 / Dim),
                                                            [](double v) { return v > 0; }, "a grid spacing > 0 [m]");
    const PorosityField<Dim> field = sampleGrid(regions, dict, start.box, spacing, timers);
    std::cout << regions.size() << " porous region(s); grid of " << field.porosity.size() << " points at " << spacing << " m\n";
    setWater(water, field, rho, V0);
    if (!fs::exists(caseDir / "constant" / "porosityProperties"))
        warning("constant/porosityProperties is missing: isphDem treats the water as clear until it exists");

    // Write: the field, then the water set replaced as a whole (assembled beside it, renamed).
    PhaseTimers::Scope output(timers, timers.phase("output"));
    const StreamFormat format = streamFormat(time.writeFormat());
    field.write(caseDir / "constant" / "porosityField");
    const fs::path setDir = time.timePath() / water.name(), tmp = setDir.string() + ".tmp";
    fs::remove_all(tmp);
    writeParticleSet(water, tmp, time.timeName() + "/" + water.name(), format);
    replaceDirectory(tmp, setDir);
    std::cout << "Wrote constant/porosityField and " << setDir.string() << '\n';
}

}  // namespace

int main(int argc, char** argv)
{
    try
    {
        ArgList args("setPorosity", "Set the porosity and grain size of fixed porous structures from system/setPorosityDict.");
        args.addDictOption("system/setPorosityDict");
        args.addNote("Writes constant/porosityField (sampled by isphDem every step) and the porosity, d50 and\n"
                     "mass fields of the water set at the start time. See doc/porousFlow.md.");
        if (!args.parse(argc, argv)) return 0;
        args.printBanner(std::cout);
        const auto start = std::chrono::steady_clock::now();
        const Dictionary dict = Dictionary::read(args.dictPath());
        const Time time(args.caseDir());
        const label dimension = timeDirectoryDimension(time.timePath());
        PhaseTimers timers;
        if (dimension == 2) run<2>(args, dict, time, timers);
        else run<3>(args, dict, time, timers);
        timers.report(std::cout, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        std::cout << "\nEnd\n";
        return 0;
    }
    catch (const std::exception& e)
    {
        return reportFatalError(e);
    }
}
