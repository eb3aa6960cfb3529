// isphDem: the sphdem solver. It reads the particle sets of the start time and builds only what
// the case contains: water and walls -> the stabilized ISPH solver (with a fixed porous medium
// if constant/porosityProperties and constant/porosityField exist); grains -> the DEM solver,
// sub-stepped inside each time step; water and grains -> both, coupled by the transmissive drag
// model (constant/couplingProperties). OpenFOAM-like log; wall time per phase at the end.

#include "dictionary/Dictionary.H"
#include "error/FatalError.H"
#include "error/NonFiniteState.H"
#include "FunctionObjectList.H"
#include "global/ArgList.H"
#include "io/ParaViewState.H"
#include "io/ParticleOutput.H"
#include "io/VTKWriter.H"
#include "profiling/PhaseTimers.H"
#include "case/CaseSettings.H"
#include "openBoundaries/Inlets.H"
#include "openBoundaries/Outlets.H"
#include "projection/EnergyGuard.H"
#include "projection/IsphSolver.H"
#include "PorousMedium.H"
#include "step/SphDemCoupling.H"
#include "solver/DemSolver.H"
#include "time/Time.H"

#include <chrono>
#include <csignal>
#include <iostream>
#include <numeric>

using namespace sphdem;
namespace fs = std::filesystem;

namespace
{

// The first SIGTERM or SIGINT asks for a write at the end of the step, then a clean stop; a second
// one (Ctrl-C again) stops at once, as the default action does.
volatile std::sig_atomic_t stopSignal = 0;
void onSignal(int signal)
{
    if (stopSignal)
    {
        std::signal(signal, SIG_DFL);
        std::raise(signal);
    }
    stopSignal = signal;
}

// Joins several wall sets into one for the solver (walls do not move, so this happens once).
template<int Dim>
ParticleSet<Dim> joinWalls(const std::vector<ParticleSet<Dim>*>& walls)
{
    ParticleSet<Dim> all("walls", ParticleKind::wall);
    auto& n = all.template addField<Vector<Dim>>("wallNormal");
    auto& d = all.template addField<scalar>("wallDistance");
    for (const ParticleSet<Dim>* w : walls)
    {
        const std::size_t first = all.append(w->size());
        for (std::size_t i = 0; i < w->size(); ++i)
        {
            all.position()[first + i] = w->position()[i];
            n[first + i] = w->template field<Vector<Dim>>("wallNormal")[i];
            d[first + i] = w->template field<scalar>("wallDistance")[i];
        }
    }
    return all;
}

// The one set of a kind, or null; two of a kind are refused.
template<int Dim>
ParticleSet<Dim>* onlySet(std::vector<ParticleSet<Dim>>& sets, ParticleKind kind, const Time& time)
{
    ParticleSet<Dim>* found = nullptr;
    for (auto& s : sets)
        if (s.kind() == kind)
        {
            if (found)
                throw FatalError(time.timePath().string(), 0, std::string("more than one ") + kindName(kind) + " set ('"
                                 + found->name() + "', '" + s.name() + "'): use one");
            found = &s;
        }
    return found;
}

template<int Dim>
void run(const ArgList& args, Time& time, PhaseTimers& timers)
{
    const fs::path caseDir = args.caseDir();
    std::vector<ParticleSet<Dim>> sets = readTimeDirectory<Dim>(time.timePath());
    std::vector<ParticleSet<Dim>*> walls;
    for (auto& s : sets)
    {
        std::cout << "Read set " << s.name() << ": " << s.size() << ' ' << kindName(s.kind()) << " particles\n";
        if (s.kind() == ParticleKind::wall) walls.push_back(&s);
    }
    ParticleSet<Dim>* water = onlySet(sets, ParticleKind::fluid, time);
    ParticleSet<Dim>* grains = onlySet(sets, ParticleKind::grain, time);
    if (!water && !grains) throw FatalError(time.timePath().string(), 0, "no water and no grain set: nothing to solve");
    const bool coupled = water && grains;
    if (coupled && fs::exists(caseDir / "constant" / "porosityField"))
        throw FatalError((caseDir / "constant" / "porosityField").string(), 0,
                         "a fixed porous medium and moving grains in one case are not supported: the porosity comes "
                         "from the grains (remove constant/porosityField; constant/porosityProperties may stay for "
                         "the transmissive drag's closure)");

    // Only what the case contains is built: water -> ISPH (walls as its boundary); grains -> DEM
    // (walls from constant/demProperties).
    const ParticleSet<Dim> wallSet = joinWalls(walls);
    std::unique_ptr<IsphSolver<Dim>> isph;
    IsphSettings<Dim> isphSettings;
    std::unique_ptr<PorousMedium<Dim>> medium;
    std::unique_ptr<SphDemCoupling<Dim>> coupling;
    if (water)
    {
        isphSettings = IsphSettings<Dim>::read(caseDir);
        // The porosity stored with the water matches its stored masses (the solver takes the
        // particle volume from both); the medium (or the grains) set it anew before each step.
        if (!coupled) medium = PorousMedium<Dim>::read(caseDir);
        else
        {
            coupling = std::make_unique<SphDemCoupling<Dim>>(caseDir, *grains, isphSettings.rho0, isphSettings.nu,
                                                             isphSettings.gravity, timers, isphSettings.meanPressureGradient);
            std::cout << '\n' << coupling->summary() << '\n';
            // Water made for a fixed medium (setPorosity) carries that medium's masses and resistance.
            for (const char* f : {"addedMass", "resistanceLinear", "d50"})
                if (water->hasField(f))
                    throw FatalError(time.timePath().string(), 0, "water set '" + water->name() + "' has the field '" + f
                                     + "' of a fixed porous medium (setPorosity): with grains the porosity comes from "
                                       "them; make the water again with createParticles");
            // A restart has the porosity (and the masses that go with it) from the run before.
            if (coupling->twoWay() && !water->hasField("porosity"))
                std::cout << "Water inside the grain bed: " << coupling->fillPores(*water, *grains)
                          << " particles hold eps rho V of water (masses scaled by the grains' porosity)\n";
        }
        const Dictionary fvSolution = Dictionary::read(caseDir / "system" / "fvSolution");
        isph = std::make_unique<IsphSolver<Dim>>(*water, walls.empty() ? nullptr : &wallSet, isphSettings,
                                                 PressureSolver::New(fvSolution, "p"), timers);
        if (coupling) coupling->setWalls(walls.empty() ? nullptr : &wallSet, std::pow(isph->spacing(), Dim));
        std::cout << "\nStabilized ISPH: " << water->size() << " water, " << wallSet.size() << " wall particles, spacing "
                  << isph->spacing() << " m, h " << isph->smoothingLength() << " m, densityRelaxation "
                  << isphSettings.densityRelaxation << "\n";
        if (medium) std::cout << medium->describe() << "\n";
    }
    Outlets<Dim> outlets = water ? Outlets<Dim>::read(caseDir) : Outlets<Dim>();
    if (!outlets.empty()) std::cout << outlets.summary() << '\n';
    Inlets<Dim> inlets = water ? Inlets<Dim>::read(caseDir, isph->spacing(), isph->supportRadius(), isphSettings.rho0, isphSettings.gravity)
                               : Inlets<Dim>();
    if (!inlets.empty())
    {
        std::cout << inlets.summary() << '\n';
        isph->setImposedWater(&inlets.imposed());
    }
    std::unique_ptr<DemSolver<Dim>> dem;
    if (grains)
    {
        dem = std::make_unique<DemSolver<Dim>>(*grains, DemSettings<Dim>::read(caseDir), readGravity<Dim>(caseDir), caseDir,
                                               time.value(), timers, time.timePath() / grains->name());
        std::cout << '\n' << dem->summary() << '\n';
    }
    std::cout << '\n';

    std::vector<const ParticleSet<Dim>*> outputSets;
    for (const auto& s : sets) outputSets.push_back(&s);
    ParticleOutput<Dim> output(caseDir, time.value());
    for (const ParticleSet<Dim>* w : walls) output.markStatic(w->name());
    output.resume(time.value(), time.timeIndex(), outputSets);
    std::vector<StateSet> stateSets;
    for (const auto& s : sets) stateSets.push_back({s.name(), s.kind()});
    writeParaViewState(caseDir, stateSets, Dim, isph ? isph->spacing() : 0.0);
    const std::size_t tOutput = timers.phase("output");
    const StreamFormat format = time.writeFormat() == Time::WriteFormat::binary ? StreamFormat::binary : StreamFormat::ascii;

    // The function objects of controlDict (measurements written to postProcessing/) and what
    // they see after each step.
    // (-noFunctionObjects: none, as in OpenFOAM.)
    static const Dictionary noFunctions;
    FunctionObjectList<Dim> functions(args.functionObjects() ? time.controlDict() : noFunctions, {caseDir, time.timeName()}, timers);
    RunState<Dim> state;
    state.water = water;
    state.grains = grains;
    for (const ParticleSet<Dim>* w : walls) state.wallSets.push_back(w);
    if (isph)
    {
        state.smoothingLength = isph->smoothingLength();
        state.spacing = isph->spacing();
        state.rho = isphSettings.rho0;
        state.gravity = isphSettings.gravity;
        state.waterOnWalls = [&, forces = typename RunState<Dim>::WallForces(), step = -1L]() mutable -> const typename RunState<Dim>::WallForces& {
            if (step != time.timeIndex()) isph->wallForces(forces.pressure, forces.viscous), step = time.timeIndex();
            return forces;
        };
    }
    else if (grains) state.gravity = readGravity<Dim>(caseDir);
    if (dem)
    {
        state.grainsOnWall = [&](const std::string& name) { return dem->wallLoad(name); };
        state.grainRotationalEnergy = [&] { return dem->rotationalEnergy(); };
    }
    functions.start(state);
    if (!functions.empty()) std::cout << functions.size() << " function object(s), writing to postProcessing/\n";

    // Water alone can only lose mechanical energy: not with grains or inlets (they bring their
    // own), a mean pressure gradient (it drives the flow) or a periodic domain (water that wraps
    // round along gravity changes its potential energy by a jump). Without gravity the scale
    // would be the kinetic energy alone, which a restart after an impact finds nearly spent.
    std::unique_ptr<EnergyGuard> energyGuard;
    const double datum = isph ? isph->lowestHeight() : 0.0;
    if (isph && !dem && inlets.empty() && !isphSettings.periodicDomain && isphSettings.meanPressureGradient.isZero()
        && !isphSettings.gravity.isZero())
    {
        const double start = isph->mechanicalEnergy(datum);  // all of it could be released
        energyGuard = std::make_unique<EnergyGuard>(start, start);
    }
    std::cout << "Starting time loop\n\n";
    bool warnedStep = false;
    // The step the case asks for (a restart's first step has grown from it).
    const double initialDeltaT = time.controlDict().get<double>("deltaT");
    // A blow-up (NonFiniteState) leaves the offending particles in VTK/<set>_error.vtp, at their
    // positions before the failed step; the times written before stay as they were.
    std::string lastWritten = time.timeName();
    const long startIndex = time.timeIndex();
    try
    {
        while (time.loop())
        {
            if (isph) std::cout << "Courant Number max: " << isph->courantNumber(time.deltaT()) << "  deltaT = " << time.deltaT() << '\n';
            else std::cout << "deltaT = " << time.deltaT() << '\n';
            std::cout << "Time = " << time.timeName() << "\n\n";
            if (dem) dem->sortByCell(time.timeIndex());
            // Every step (a permutation costs a few per cent of a search): the step's pair lists then
            // come in ascending index, which its pressure rows rely on to skip a sort.
            if (isph) isph->sortByCell();
            // Open boundaries act between steps (so that the function objects see the water the step
            // made): the flow's water leaves through the outlets, the inlets release what crossed
            // their planes and refill their buffers, whose motion the solver then takes as given.
            if (!outlets.empty())
            {
                outlets.apply(*water);
                outlets.report(std::cout);
            }
            if (!inlets.empty())
            {
                inlets.feed(*water);
                inlets.report(std::cout);
            }
            const bool wet = !water || water->size() > 0;
            if (!wet)
            {
                std::cout << "All the water has left through the outlets: writing this time and stopping\n";
                time.writeAndStop();
            }
            if (coupling && wet)
            {
                coupling->advance(*water, *dem, time.deltaT());
                if (coupling->twoWay()) isph->setCouplingTerms(&coupling->waterAcceleration(), &coupling->porosityRate());
                std::cout << coupling->stepReport() << '\n';
            }
            if (isph && wet)
            {
                if (medium) isph->setMaxViscosityFactor(medium->apply(*water, isphSettings.nu));
                isph->step(time.deltaT());
                if (energyGuard) energyGuard->check(isph->mechanicalEnergy(datum), time.value(), [&] { return isph->fastestParticle(); });
                isph->lastSolve().print(std::cout, "p");
                std::cout << "Free-surface particles = " << isph->nFreeSurface() << ", max |U| = " << isph->maxSpeed() << '\n';
                if (time.timeIndex() == startIndex + 1 && water->size() > 0)
                    std::cout << "Neighbour pairs: " << double(isph->nPairs()) / double(water->size())
                              << " per water particle; pressure matrix: " << isph->nPressureRows() << " rows, "
                              << double(isph->nPressureNonZeros()) / double(std::max<std::size_t>(isph->nPressureRows(), 1))
                              << " non-zeros per row\n";
                // The implicit resistance has no step limit; an explicit one would need dt < 2 / rate.
                if (medium && isph->resistanceRate() > 0)
                    std::cout << "Porous resistance: fastest decay " << isph->resistanceRate() << " 1/s (explicit limit "
                              << 2 / isph->resistanceRate() << " s, step " << time.deltaT() << " s)\n";
            }
            if (dem)
            {
                if (!coupling || !wet) dem->advance(time.deltaT());
                std::cout << "DEM: " << dem->subStepsLastAdvance() << " sub-steps of " << dem->lastSubStep() << " s, "
                          << dem->nGrainContacts() << " grain and " << dem->nWallContacts() << " wall contacts, max overlap "
                          << 100 * dem->maxOverlapRatio() << "% of d, max |U| = " << dem->maxSpeed()
                          << ", kinetic energy " << dem->translationalEnergy() + dem->rotationalEnergy() << " J\n";
            }
            // The next step is chosen before the write, so that a time directory holds the step an
            // uninterrupted run takes next and a restart from it continues step for step. (Grains only:
            // the outer step stays as controlDict says, DEM sub-steps inside.)
            if (isph)
            {
                const double stable = std::min(isph->stableDeltaT(time.maxCo()), coupling ? coupling->stableDeltaT() : 1e300);
                // A step a thousand times below the requested one means the flow has blown up: stop
                // cleanly instead of crawling on towards NaN. (Impacts take the step down by 10-20 times;
                // a coupled run that blew up at 2 mm crawled on at 1e-4 of its first step, 150 km/s.)
                if (stable < 1e-3 * initialDeltaT)
                    throw FatalError("the stable time step fell to " + std::to_string(stable) + " s at t = " + time.timeName()
                                     + " (max |U| = " + std::to_string(isph->maxSpeed()) + " m/s): the flow is unstable");
                if (!time.adjustTimeStep() && stable < time.deltaT() && !warnedStep)
                {
                    warning("deltaT " + std::to_string(time.deltaT()) + " s exceeds the stable step " + std::to_string(stable)
                            + " s (CFL, viscous, acceleration and drag limits): using the stable step");
                    warnedStep = true;
                }
                time.setDeltaT(stable);
            }
            if (stopSignal) time.writeAndStop();
            if (time.writeTime())
            {
                PhaseTimers::Scope s(timers, tOutput);
                output.write(time.timeName(), time.value(), time.timeIndex(), format, outputSets, [&](const fs::path& dir)
                {
                    time.writeState(dir);
                    if (dem) dem->writeContactHistory(dir / grains->name());
                });
                time.recordWrite(time.timeName());
                lastWritten = time.timeName();
                std::cout << "Writing time " << time.timeName() << '\n';
            }
            state.time = time.value(), state.timeIndex = time.timeIndex();
            state.writeTime = time.writeTime(), state.lastStep = !time.running();
            functions.execute(state);
            time.printExecutionTime(std::cout);
        }
    }
    catch (const NonFiniteState& e)
    {
        for (const ParticleSet<Dim>& s : sets)
            if (s.name() == e.set())
            {
                ParticleSet<Dim> bad(s);
                std::vector<char> keep(s.size(), 0);
                for (std::size_t i : e.particles())
                    if (i < keep.size()) keep[i] = 1;
                bad.keep(keep);
                const fs::path file = caseDir / "VTK" / (s.name() + "_error.vtp");
                fs::create_directories(file.parent_path());
                writeVTP(bad, file);
                std::cerr << "\nWrote the " << bad.size() << " offending particle(s) of set '" << s.name() << "' to " << file.string()
                          << "; the last time written is " << lastWritten << "\n";
            }
        throw;
    }
    if (!inlets.empty() || !outlets.empty())
    {
        const auto& m = water->template field<scalar>("mass");
        std::cout << "Open boundaries: " << inlets.massIn() << " kg in, " << outlets.massOut() << " kg out, "
                  << std::accumulate(m.begin(), m.end(), 0.0) << " kg held (with the inlets' buffers)\n";
    }
    if (stopSignal && lastWritten == time.timeName() && time.timeIndex() > startIndex)
        std::cout << "Stopped by signal " << stopSignal << " after writing time " << time.timeName() << '\n';
    else if (stopSignal) std::cout << "Stopped by signal " << stopSignal << " before taking a step\n";
}

}  // namespace

int main(int argc, char** argv)
{
    try
    {
        ArgList args("isphDem", "Stabilized ISPH water solver with DEM grains (SPH-DEM, transmissive drag model).");
        args.addNote("Reads the particle sets of the start time (made by createParticles) and the case\n"
                     "dictionaries; writes time directories and VTK/<set>.pvd. SIGTERM or SIGINT write the\n"
                     "current time and stop cleanly (a second one stops at once).");
        if (!args.parse(argc, argv)) return 0;
        // From the start, so that a signal during the set-up is not fatal: the first step writes and stops.
        std::signal(SIGTERM, onSignal);
        std::signal(SIGINT, onSignal);
        args.printBanner(std::cout);
        const auto start = std::chrono::steady_clock::now();
        PhaseTimers timers;
        Time time(args.caseDir());
        std::cout << "Create time\n\nStarting from time " << time.timeName() << "\n\n";
        if (timeDirectoryDimension(time.timePath()) == 2) run<2>(args, time, timers);
        else run<3>(args, time, timers);
        timers.report(std::cout, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        std::cout << "\nEnd\n";
        return 0;
    }
    catch (const std::exception& e)
    {
        return reportFatalError(e);
    }
}
