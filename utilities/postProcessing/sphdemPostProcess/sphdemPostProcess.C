// sphdemPostProcess: runs function objects of system/controlDict over a case's written times, as
// OpenFOAM's postProcess -func does: each selected time is read back and measured as the run
// measured it at that step, into the same postProcessing/<name>/<first time>/<name>.dat. The
// objects that read what only the solver's step knows (forces: the pair terms of the last step)
// are refused, naming them.

#include "CouplingSettings.H"
#include "FunctionObjectList.H"
#include "case/CaseSettings.H"
#include "dictionary/Dictionary.H"
#include "error/FatalError.H"
#include "global/ArgList.H"
#include "io/NativeFieldIO.H"
#include "projection/IsphSettings.H"
#include "runTimeSelection/RunTimeSelection.H"
#include "profiling/PhaseTimers.H"
#include "grains/Spin.H"
#include "solver/DemSettings.H"
#include "time/TimeSelector.H"

#include <chrono>
#include <iostream>
#include <memory>

using namespace sphdem;
namespace fs = std::filesystem;

namespace
{

// The functions entries to run: those -func names (all by default), each checked to exist and to
// be measurable from the written fields.
Dictionary chosenFunctions(const ArgList& args, const Dictionary& controlDict)
{
    const Entry* all = controlDict.find("functions");
    if (!all || !all->isDict()) throw FatalError(controlDict.file(), 0, "no 'functions' dictionary: there is nothing to run");
    std::vector<std::string> names = all->dict().keys();
    if (args.found("func"))
    {
        const std::string list = args.option("func");
        names = Dictionary::parse("func " + (list.find('(') == std::string::npos ? "(" + list + ")" : list) + ";", "-func")
                    .get<std::vector<std::string>>("func");
    }
    auto functions = std::make_unique<Dictionary>();
    for (const std::string& name : names)
    {
        const Entry* e = all->dict().find(name);
        if (!e || !e->isDict()) unknownSelection("function object", name, all->dict().keys(), controlDict.file(), all->line, "-func");
        if (e->dict().getOrDefault<std::string>("type", "") == "forces")
            throw FatalError(e->file, e->line, "function object '" + name + "' (forces) reads the water's and the grains' forces of the "
                                                   "solver's last step, which no time directory holds: it runs during isphDem only");
        functions->add(*e);
    }
    Dictionary chosen;
    chosen.add(Entry("functions", false, std::move(functions)));
    return chosen;
}

// What the solver tells the function objects of the water: its kernel, spacing and density.
template<int Dim>
void describeWater(const fs::path& caseDir, double smoothingLengthRatio, RunState<Dim>& state)
{
    if (!state.water) return;
    state.spacing = state.water->spacing();
    if (!(state.spacing > 0))
        throw FatalError((caseDir / "setProperties").string(), 0, "set '" + state.water->name() + "' records no lattice spacing");
    state.smoothingLength = smoothingLengthRatio * state.spacing;
    state.rho = IsphSettings<Dim>::read(caseDir).rho0;
}

// And of the grains: the coupling's porosity floor, and their rotational energy (the DEM's
// moments of inertia).
template<int Dim>
void describeGrains(const fs::path& caseDir, RunState<Dim>& state)
{
    if (!state.grains) return;
    if (state.water && fs::exists(caseDir / "constant" / "couplingProperties"))
    {
        const CouplingSettings coupling = CouplingSettings::read(caseDir);
        if (coupling.twoWay) state.porosityFloor = coupling.minPorosity;
    }
    if (!state.grains->hasField("omega")) return;
    const DemSettings<Dim> dem = DemSettings<Dim>::read(caseDir);
    const ParticleSet<Dim>& grains = *state.grains;
    state.grainRotationalEnergy = [dem, &grains] {
        const auto& w = grains.template field<Spin<Dim>>("omega");
        const auto& m = grains.template field<scalar>("mass");
        const auto& d = grains.template field<scalar>("d");
        double e = 0;
        for (std::size_t i = 0; i < w.size(); ++i) e += 0.5 * dem.momentOfInertia(m[i], d[i]) * spinNorm(w[i]) * spinNorm(w[i]);
        return e;
    };
}

template<int Dim>
void run(const ArgList& args, const std::vector<std::pair<double, std::string>>& times, PhaseTimers& timers)
{
    const fs::path caseDir = args.caseDir();
    const Dictionary controlDict = Dictionary::read(caseDir / "system" / "controlDict");
    FunctionObjectList<Dim> functions(chosenFunctions(args, controlDict), FunctionObjectContext{caseDir, times.front().second}, timers);
    const double smoothingLengthRatio = readKernelSettings(caseDir).smoothingLengthRatio;
    const Vector<Dim> gravity = readGravity<Dim>(caseDir);
    for (std::size_t k = 0; k < times.size(); ++k)
    {
        std::cout << "Time = " << times[k].second << " [" << k + 1 << '/' << times.size() << "]\n";
        std::vector<ParticleSet<Dim>> sets = readTimeDirectory<Dim>(caseDir / times[k].second);
        RunState<Dim> state;
        state.time = times[k].first;
        state.writeTime = true;
        state.lastStep = k + 1 == times.size();
        state.gravity = gravity;
        const fs::path timeState = caseDir / times[k].second / "uniform" / "time";
        if (fs::exists(timeState)) state.timeIndex = long(Dictionary::read(timeState).get<label>("index"));
        for (const ParticleSet<Dim>& s : sets)
        {
            if (s.kind() == ParticleKind::fluid) state.water = &s;
            else if (s.kind() == ParticleKind::grain) state.grains = &s;
            else state.wallSets.push_back(&s);
        }
        describeWater(caseDir, smoothingLengthRatio, state);
        describeGrains(caseDir, state);
        if (k == 0) functions.start(state);
        functions.execute(state);
    }
}

}  // namespace

int main(int argc, char** argv)
{
    try
    {
        ArgList args("sphdemPostProcess", "Runs function objects of system/controlDict over the written times (as postProcess -func).");
        args.addOption("func", "names", "only these entries of controlDict's functions, e.g. 'waterFront' or '(waterFront beads)'");
        timeSelector::addOptions(args, "process");
        args.addNote("Writes postProcessing/<name>/<first time>/<name>.dat, one row per time, as the run writes them.\n"
                     "Objects that read the solver's last step (forces) run during isphDem only.");
        if (!args.parse(argc, argv)) return 0;
        args.printBanner(std::cout);
        const auto start = std::chrono::steady_clock::now();
        PhaseTimers timers;
        const auto times = timeSelector::select(args);
        if (timeDirectoryDimension(args.caseDir() / times.front().second) == 2) run<2>(args, times, timers);
        else run<3>(args, times, timers);
        timers.report(std::cout, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        std::cout << "\nEnd\n";
        return 0;
    }
    catch (const std::exception& e)
    {
        return reportFatalError(e);
    }
}
