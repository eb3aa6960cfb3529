#include "CoupledSolver.H"
#include "ParallelRun.H"

#include "dictionary/Dictionary.H"
#include "error/FatalError.H"
#include "error/NonFiniteState.H"
#include "io/ParaViewState.H"
#include "io/VTKWriter.H"
#include "case/CaseSettings.H"
#include "time/RunProgress.H"
#include "primitives/NumberText.H"

#include <omp.h>

#include <iostream>
#include <limits>
#include <numeric>

namespace sphdem
{

namespace fs = std::filesystem;

namespace
{

// Joins several wall sets into one for the water (walls do not move, so this happens once).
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

}  // namespace

template<int Dim>
CoupledSolver<Dim>::CoupledSolver(const ArgList& args, Time& time, PhaseTimers& timers, const volatile std::sig_atomic_t& stopSignal,
                                  const ParallelRun* parallel)
    : args_(args), time_(time), timers_(timers), stopSignal_(stopSignal), parallel_(parallel), caseDir_(args.caseDir()),
      wallSet_("walls", ParticleKind::wall), threads_(omp_get_max_threads())
{
    readSets();
    if (parallel_) refuseWaterInParallel();
    // Only what the case contains is built: water -> ISPH (walls as its boundary); grains -> DEM
    // (walls from constant/demProperties); both -> the coupling.
    wallSet_ = joinWalls(walls_);
    if (water_) buildWater();
    buildOpenBoundaries();
    if (grains_) buildGrains();
    std::cout << '\n';
    startOutput();
    startFunctionObjects();
    startEnergyGuard();
    initialDeltaT_ = time_.controlDict().template get<double>("deltaT");
    lastWritten_ = time_.timeName();
    startIndex_ = time_.timeIndex();
}

template<int Dim>
void CoupledSolver<Dim>::readSets()
{
    sets_ = readTimeDirectory<Dim>(time_.timePath());
    for (auto& s : sets_)
    {
        std::cout << "Read set " << s.name() << ": " << s.size() << ' ' << kindName(s.kind()) << " particles"
                  << (parallel_ ? " (processor0's)" : "") << '\n';
        if (s.kind() == ParticleKind::wall) walls_.push_back(&s);
    }
    water_ = onlySet(sets_, ParticleKind::fluid, time_);
    grains_ = onlySet(sets_, ParticleKind::grain, time_);
    if (!water_ && !grains_) throw FatalError(time_.timePath().string(), 0, "no water and no grain set: nothing to solve");
    if (water_ && grains_ && fs::exists(caseDir_ / "constant" / "porosityField"))
        throw FatalError((caseDir_ / "constant" / "porosityField").string(), 0,
                         "a fixed porous medium and moving grains in one case are not supported: the porosity comes "
                         "from the grains (remove constant/porosityField; constant/porosityProperties may stay for "
                         "the transmissive drag's closure)");
}

template<int Dim>
void CoupledSolver<Dim>::buildWater()
{
    isphSettings_ = IsphSettings<Dim>::read(caseDir_);
    // The porosity stored with the water matches its stored masses (the solver takes the particle
    // volume from both); the medium (or the grains) set it anew before each step.
    if (grains_) buildCoupling();
    else if (auto medium = PorousMedium<Dim>::read(caseDir_))
        medium_ = std::make_unique<PorousMediumTerm<Dim>>(std::move(*medium), isphSettings_.nu);
    const Dictionary fvSolution = Dictionary::read(caseDir_ / "system" / "fvSolution");
    const ParticleSet<Dim>* walls = walls_.empty() ? nullptr : &wallSet_;
    isph_ = std::make_unique<IsphSolver<Dim>>(*water_, walls, isphSettings_, PressureSolver::New(fvSolution, "p"), timers_);
    if (medium_) isph_->addTerm(*medium_);
    const fs::path solverState = time_.timePath() / water_->name() / pressureSolverStateFile;
    if (fs::exists(solverState)) isph_->readSolverState(solverState);
    if (coupling_)
    {
        coupling_->setWalls(walls, std::pow(isph_->spacing(), Dim));
        isph_->addTerm(*coupling_);
    }
    std::cout << "\nStabilized ISPH: " << water_->size() << " water, " << wallSet_.size() << " wall particles, spacing "
              << isph_->spacing() << " m, h " << isph_->smoothingLength() << " m, densityRelaxation "
              << isphSettings_.densityRelaxation << "\n";
    if (medium_) std::cout << medium_->medium().describe() << "\n";
}

template<int Dim>
void CoupledSolver<Dim>::buildCoupling()
{
    coupling_ = std::make_unique<SphDemCoupling<Dim>>(caseDir_, *grains_, isphSettings_.rho0, isphSettings_.nu, isphSettings_.gravity,
                                                      timers_, isphSettings_.meanPressureGradient);
    std::cout << '\n' << coupling_->summary() << '\n';
    // Water made for a fixed medium (setPorosity) carries that medium's masses and grain size.
    if (water_->hasField("d50"))
        throw FatalError(time_.timePath().string(), 0, "water set '" + water_->name() + "' has the field 'd50' of a fixed porous "
                         "medium (setPorosity): with grains the porosity comes from them; make the water again with createParticles");
    // A restart has the porosity (and the masses that go with it) from the run before.
    if (coupling_->twoWay() && !water_->hasField("porosity"))
        std::cout << "Water inside the grain bed: " << coupling_->fillPores(*water_, *grains_)
                  << " particles hold eps rho V of water (masses scaled by the grains' porosity)\n";
}

template<int Dim>
void CoupledSolver<Dim>::buildOpenBoundaries()
{
    if (!water_) return;
    outlets_ = Outlets<Dim>::read(caseDir_);
    if (!outlets_.empty()) std::cout << outlets_.summary() << '\n';
    inlets_ = Inlets<Dim>::read(caseDir_, isph_->spacing(), isph_->supportRadius(), isphSettings_.rho0, isphSettings_.gravity);
    if (inlets_.empty()) return;
    std::cout << inlets_.summary() << '\n';
    isph_->setImposedWater(&inlets_.imposed());
}

template<int Dim>
void CoupledSolver<Dim>::refuseWaterInParallel() const
{
    if (water_)
        throw FatalError(time_.timePath().string(), 0, "isphDem -parallel runs grain-only cases so far: the water set '" + water_->name()
                                                           + "' needs the pressure equation across processes, which is not there yet "
                                                             "(run it without -parallel, after reconstructPar)");
    if (args_.found("dryRun")) throw FatalError("-dryRun is for one process: run it without -parallel on the case before decomposePar");
}

template<int Dim>
std::unique_ptr<DistributedGrains<Dim>> CoupledSolver<Dim>::distributeGrains(const DemSettings<Dim>& dem) const
{
    // The subdomains are the processes (whatever numberOfSubdomains says now); the ghosts reach
    // as far as a DEM pair does.
    DecompositionSettings settings = DecompositionSettings::read(caseDir_ / "system" / "decomposeParDict");
    settings.subdomains = parallel_->size();
    auto halo = std::make_unique<DistributedGrains<Dim>>(settings, grains_->size(), settings.weight(grains_->name(), grains_->kind()));
    const auto& d = grains_->template field<scalar>("d");
    const double largest = d.empty() ? 0.0 : double(*std::max_element(d.begin(), d.end()));
    halo->setReach(halo->max(largest) * (1 + dem.neighbourSkin));
    return halo;
}

template<int Dim>
void CoupledSolver<Dim>::buildGrains()
{
    DemSettings<Dim> settings = DemSettings<Dim>::read(caseDir_);
    if (parallel_) halo_ = distributeGrains(settings);
    dem_ = std::make_unique<DemSolver<Dim>>(*grains_, std::move(settings), readGravity<Dim>(caseDir_), caseDir_, time_.value(), timers_,
                                            time_.timePath() / grains_->name(), halo_.get());
    std::cout << '\n' << dem_->summary() << '\n';
    if (halo_) std::cout << "  ghosts within " << halo_->reach() << " m of each subdomain: " << long(halo_->sum(long(halo_->ghosts())))
                         << " (on processor0: " << halo_->ghosts() << " ghosts for " << halo_->owned() << " grains)\n";
}

template<int Dim>
const std::vector<const ParticleSet<Dim>*>& CoupledSolver<Dim>::setsToWrite()
{
    if (!halo_) return outputSets_;
    ownedGrains_ = std::make_unique<ParticleSet<Dim>>(*grains_);
    for (const std::string& name : ownedGrains_->fieldNames()) ownedGrains_->fieldBase(name).resize(halo_->owned());
    writtenSets_ = outputSets_;
    for (auto& set : writtenSets_)
        if (set == grains_) set = ownedGrains_.get();
    return writtenSets_;
}

template<int Dim>
void CoupledSolver<Dim>::startOutput()
{
    for (const auto& s : sets_) outputSets_.push_back(&s);
    output_ = std::make_unique<ParticleOutput<Dim>>(time_.timesDir(), time_.value());  // (in parallel: processor<N>/)
    for (const ParticleSet<Dim>* w : walls_) output_->markStatic(w->name());
    tOutput_ = timers_.phase("output");
    if (args_.found("dryRun")) return;  // writes nothing
    if (parallel_) output_->joinPieces(caseDir_, parallel_->size(), parallel_->master());
    output_->resume(time_.value(), time_.timeIndex(), setsToWrite());
    if (parallel_ && !parallel_->master()) return;  // (the master's state opens the joined series)
    std::vector<StateSet> stateSets;
    for (const auto& s : sets_) stateSets.push_back({s.name(), s.kind()});
    writeParaViewState(caseDir_, stateSets, Dim, isph_ ? isph_->spacing() : 0.0);
}

template<int Dim>
void CoupledSolver<Dim>::startFunctionObjects()
{
    // The function objects of controlDict (measurements written to postProcessing/) and what
    // they see after each step (-noFunctionObjects: none, as in OpenFOAM).
    static const Dictionary noFunctions;
    functions_ = std::make_unique<FunctionObjectList<Dim>>(args_.functionObjects() ? time_.controlDict() : noFunctions,
                                                           FunctionObjectContext{caseDir_, time_.timeName()}, timers_);
    state_.water = water_;
    state_.grains = grains_;
    for (const ParticleSet<Dim>* w : walls_) state_.wallSets.push_back(w);
    if (isph_)
    {
        state_.smoothingLength = isph_->smoothingLength();
        state_.spacing = isph_->spacing();
        state_.rho = isphSettings_.rho0;
        state_.gravity = isphSettings_.gravity;
        state_.waterOnWalls = [this, forces = typename RunState<Dim>::WallForces(), step = -1L]() mutable
            -> const typename RunState<Dim>::WallForces& {
            if (step != time_.timeIndex()) isph_->wallForces(forces.pressure, forces.viscous), step = time_.timeIndex();
            return forces;
        };
    }
    else if (grains_) state_.gravity = readGravity<Dim>(caseDir_);
    if (coupling_ && coupling_->twoWay()) state_.porosityFloor = coupling_->porosityFloor();
    if (dem_)
    {
        state_.grainsOnWall = [this](const std::string& name) { return dem_->wallLoad(name); };
        state_.grainRotationalEnergy = [this] { return dem_->rotationalEnergy(); };
    }
    functions_->start(state_);
    if (!functions_->empty()) std::cout << functions_->size() << " function object(s), writing to postProcessing/\n";
}

template<int Dim>
void CoupledSolver<Dim>::startEnergyGuard()
{
    // Water alone can only lose mechanical energy: not with grains or inlets (they bring their
    // own), a mean pressure gradient (it drives the flow) or a periodic domain (water that wraps
    // round along gravity changes its potential energy by a jump). Without gravity the scale
    // would be the kinetic energy alone, which a restart after an impact finds nearly spent.
    datum_ = isph_ ? isph_->lowestHeight() : 0.0;
    if (isph_ && !dem_ && inlets_.empty() && !isphSettings_.periodicDomain && isphSettings_.meanPressureGradient.isZero()
        && !isphSettings_.gravity.isZero())
    {
        const double start = isph_->mechanicalEnergy(datum_);  // all of it could be released
        energyGuard_ = std::make_unique<EnergyGuard>(start, start);
    }
}

template<int Dim>
void CoupledSolver<Dim>::refuseUnsteppableStart() const
{
    // Inputs beyond any water flow (g, nu or a velocity of 1e300) make the stable step vanish:
    // the first step would overflow and stop on a non-finite velocity without saying why. The
    // same bound as chooseNextStep's, said before the first step with the input behind it.
    if (!isph_) return;
    StepLimit limit = StepLimit::none;
    const double stable = isph_->stableDeltaT(time_.maxCo(), &limit);
    refuseStepFarBelowStable(stable);
    if (stable >= 1e-3 * initialDeltaT_) return;
    const std::string step = " makes the stable time step " + numberText(stable) + " s, below a thousandth of deltaT "
                             + numberText(initialDeltaT_) + " s in system/controlDict";
    const auto entryOf = [&](const std::string& file, const std::string& key) {
        const Dictionary d = Dictionary::read(caseDir_ / file);
        const Entry* e = d.find(key);
        return std::make_pair(d.file(), e ? e->line : 0);
    };
    if (limit == StepLimit::viscous)
    {
        const auto [file, line] = entryOf("constant/transportProperties", "nu");
        throw FatalError(file, line, "entry 'nu': a viscosity of " + numberText(isphSettings_.nu) + " m^2/s" + step
                                         + ": expected the kinematic viscosity of the water (1e-6 m^2/s)");
    }
    if (limit == StepLimit::acceleration || limit == StepLimit::waveCourant)
    {
        // The acceleration bound, or the surface waves' speed sqrt(g depth): both from g.
        const auto [file, line] = entryOf("constant/g", "value");
        throw FatalError(file, line, "entry 'value': a gravity of " + numberText(isphSettings_.gravity.stableNorm()) + " m/s^2"
                                         + (limit == StepLimit::waveCourant ? " (through the surface waves' speed)" : "") + step
                                         + ": expected the gravity of a water flow (9.81 m/s^2), or a deltaT nearer the stable step");
    }
    throw FatalError((time_.timePath() / water_->name() / "U").string(), 0,
                     "the water's fastest particle moves at " + numberText(isph_->maxSpeed()) + " m/s, which" + step
                         + ": expected the speeds of a water flow (createParticlesDict: velocity)");
}

template<int Dim>
void CoupledSolver<Dim>::refuseStepFarBelowStable(double stable) const
{
    // The density-invariance term corrects a fraction densityRelaxation of the density error in
    // every step, whatever its length: a fixed step far below the stable one turns that into a
    // kick (still water restarted with deltaT 1e-9 s reached 130 m/s in two steps).
    if (time_.adjustTimeStep() || isphSettings_.densityRelaxation == 0 || time_.deltaT() >= 1e-3 * stable) return;
    const fs::path file = caseDir_ / "system" / "controlDict";
    throw FatalError(file.string(), time_.controlDict().find("deltaT")->line,
                     "entry 'deltaT': a fixed step of " + numberText(time_.deltaT()) + " s is below a thousandth of the stable step "
                         + numberText(stable) + " s: the density relaxation (system/fvSolution ISPH densityRelaxation "
                         + numberText(isphSettings_.densityRelaxation)
                         + ") corrects the density error within one step, so steps this short kick the water. Expected adjustTimeStep yes, "
                           "a step within a thousand times the stable one, or densityRelaxation 0");
}

template<int Dim>
void CoupledSolver<Dim>::run()
{
    refuseUnsteppableStart();
    if (args_.found("dryRun")) return dryRun();
    std::cout << "Starting time loop\n\n";
    RunProgress progress(time_.progressInterval(), time_.value(), time_.timeIndex(), time_.elapsedClockTime());
    try
    {
        while (time_.loop())
        {
            step();
            progress.setInterval(time_.progressInterval());  // runTimeModifiable
            progress.update(std::cout, time_.value(), time_.endTime(), time_.timeIndex(), time_.elapsedClockTime());
        }
    }
    catch (const NonFiniteState& e)
    {
        writeOffending(e);
        throw;
    }
    progress.finish(std::cout, time_.value(), time_.endTime(), time_.timeIndex(), time_.elapsedClockTime());
    reportEnd();
}

template<int Dim>
void CoupledSolver<Dim>::step()
{
    omp_set_num_threads(threads_.threads());
    const double start = omp_get_wtime();
    advanceOneStep();
    if (threads_.record(omp_get_wtime() - start))
        std::cout << "Threads: " << threads_.chosen() << " from here on (a trial: " << threads_.lastTrial() << ")\n";
    // (a signal may reach the processes of a run in parallel in different steps: all stop at the first)
    if (parallel_ ? parallel_->anyProcess(stopSignal_ != 0) : stopSignal_ != 0) time_.writeAndStop();
    writeAndExecute();
}

template<int Dim>
void CoupledSolver<Dim>::advanceOneStep()
{
    if (isph_) std::cout << "Courant Number max: " << isph_->courantNumber(time_.deltaT()) << "  deltaT = " << time_.deltaT() << '\n';
    else std::cout << "deltaT = " << time_.deltaT() << '\n';
    std::cout << "Time = " << time_.timeName() << "\n\n";
    sortByCell();
    applyOpenBoundaries();
    advanceGrains();
    if (isph_ && wet_) advanceWater();
    reportGrains();
    // The next step is chosen before the write, so that a time directory holds the step an
    // uninterrupted run takes next and a restart from it continues step for step.
    chooseNextStep();
}

template<int Dim>
void CoupledSolver<Dim>::sortByCell()
{
    if (dem_) dem_->sortByCell(time_.timeIndex());
    // Every step (a permutation costs a few per cent of a search): the step's pair lists then come
    // in ascending index, which its pressure rows rely on to skip a sort.
    if (isph_) isph_->sortByCell();
}

template<int Dim>
void CoupledSolver<Dim>::applyOpenBoundaries()
{
    // Between steps (so that the function objects saw the water the last step made): the flow's
    // water leaves through the outlets, the inlets release what crossed their planes and refill
    // their buffers, whose motion the water step then takes as given.
    if (!outlets_.empty())
    {
        outlets_.apply(*water_);
        outlets_.report(std::cout);
    }
    if (!inlets_.empty())
    {
        inlets_.feed(*water_);
        inlets_.report(std::cout);
    }
    wet_ = !water_ || water_->size() > 0;
    if (wet_) return;
    std::cout << "All the water has left through the outlets: writing this time and stopping\n";
    time_.writeAndStop();
}

template<int Dim>
void CoupledSolver<Dim>::advanceGrains()
{
    // The one place the DEM advances: with water, inside the coupling (porosity and loads at the
    // step's start, DEM sub-cycles with the drag implicit, the reaction for the water's step).
    if (!dem_) return;
    if (coupling_ && wet_)
    {
        coupling_->advance(*water_, *dem_, time_.deltaT());
        std::cout << coupling_->stepReport() << '\n';
    }
    else dem_->advance(time_.deltaT());
}

template<int Dim>
void CoupledSolver<Dim>::advanceWater()
{
    isph_->step(time_.deltaT());
    if (energyGuard_) energyGuard_->check(isph_->mechanicalEnergy(datum_), time_.value(), [&] { return isph_->fastestParticle(); });
    reportWaterStep();
}

template<int Dim>
void CoupledSolver<Dim>::reportWaterStep() const
{
    isph_->lastSolve().print(std::cout, "p");
    std::cout << "Free-surface particles = " << isph_->nFreeSurface() << ", max |U| = " << isph_->maxSpeed() << '\n';
    if (time_.timeIndex() == startIndex_ + 1 && water_->size() > 0)
        std::cout << "Neighbour pairs: " << double(isph_->nPairs()) / double(water_->size()) << " per water particle; pressure matrix: "
                  << isph_->nPressureRows() << " rows, "
                  << double(isph_->nPressureNonZeros()) / double(std::max<std::size_t>(isph_->nPressureRows(), 1)) << " non-zeros per row\n";
    // The implicit resistance has no step limit; an explicit one would need dt < 2 / rate.
    if (medium_ && isph_->resistanceRate() > 0)
        std::cout << "Porous resistance: fastest decay " << isph_->resistanceRate() << " 1/s (explicit limit "
                  << 2 / isph_->resistanceRate() << " s, step " << time_.deltaT() << " s)\n";
}

template<int Dim>
void CoupledSolver<Dim>::reportGrains() const
{
    if (!dem_) return;
    std::cout << "DEM: " << dem_->subStepsLastAdvance() << " sub-steps of " << dem_->lastSubStep() << " s, " << dem_->nGrainContacts()
              << " grain and " << dem_->nWallContacts() << " wall contacts, max overlap " << 100 * dem_->maxOverlapRatio()
              << "% of d, max |U| = " << dem_->maxSpeed() << ", kinetic energy " << dem_->translationalEnergy() + dem_->rotationalEnergy()
              << " J\n";
}

template<int Dim>
double CoupledSolver<Dim>::stableStep(const char*& limitName) const
{
    StepLimit limit = StepLimit::none;
    double stable = isph_->stableDeltaT(time_.maxCo(), &limit);
    limitName = stepLimitName(limit);
    const double dragLimit = coupling_ ? coupling_->stableDeltaT() : std::numeric_limits<double>::max();
    if (dragLimit < stable) stable = dragLimit, limitName = "the grains' drag on the water";
    return stable;
}

template<int Dim>
void CoupledSolver<Dim>::chooseNextStep()
{
    // Grains only: the outer step stays as controlDict says, DEM sub-steps inside.
    if (!isph_) return;
    const char* limitName = nullptr;
    const double stable = stableStep(limitName);
    // A step a thousand times below the requested one means the flow has blown up: stop cleanly
    // instead of crawling on towards NaN. (Impacts take the step down by 10-20 times; a coupled
    // run that blew up at 2 mm crawled on at 1e-4 of its first step, 150 km/s.)
    if (stable < 1e-3 * initialDeltaT_)
        throw FatalError("the stable time step fell to " + numberText(stable) + " s at t = " + time_.timeName()
                         + " (max |U| = " + numberText(isph_->maxSpeed()) + " m/s): the flow is unstable");
    if (!time_.adjustTimeStep() && stable < time_.deltaT() && !warnedStep_)
    {
        warning("deltaT " + numberText(time_.deltaT()) + " s exceeds the stable step " + numberText(stable) + " s (limited by "
                + limitName + "): using the stable step");
        warnedStep_ = true;
    }
    // Said when it changes: which limit chose the step (maxCo means what it says only where it does).
    const char* limitedBy = time_.setDeltaT(stable) ? limitName : controlDictLimit;
    if (time_.adjustTimeStep() && limitedBy != lastLimit_) std::cout << "deltaT limited by " << limitedBy << '\n';
    lastLimit_ = limitedBy;
}

template<int Dim>
void CoupledSolver<Dim>::writeAndExecute()
{
    if (time_.writeTime())
    {
        PhaseTimers::Scope s(timers_, tOutput_);
        const StreamFormat format = streamFormat(time_.writeFormat());
        // A run continued from a scheduled write meets that write in the uninterrupted run too,
        // where the pressure solver forgets what it kept (GAMG's hierarchy is built anew); a stop
        // between them writes what it kept instead.
        const bool keepSolverState = isph_ && !time_.scheduledWrite();
        output_->write(time_.timeName(), time_.value(), time_.timeIndex(), format, setsToWrite(), [&](const fs::path& dir) {
            time_.writeState(dir);
            if (dem_) dem_->writeContactHistory(dir / grains_->name());
            if (keepSolverState) isph_->writeSolverState(dir / water_->name() / pressureSolverStateFile);
        });
        time_.recordWrite(time_.timeName());
        lastWritten_ = time_.timeName();
        if (isph_ && !keepSolverState) isph_->restartPoint();
        std::cout << "Writing time " << time_.timeName() << '\n';
    }
    state_.time = time_.value(), state_.timeIndex = time_.timeIndex();
    state_.writeTime = time_.writeTime(), state_.lastStep = !time_.running();
    if (halo_) executeFunctionObjects();
    else functions_->execute(state_);
    time_.printExecutionTime(std::cout);
}

template<int Dim>
void CoupledSolver<Dim>::executeFunctionObjects()
{
    // The master's objects decide (their runTime intervals advance on it alone). What they read
    // of the DEM that is a sum over processes is taken here, by every process.
    if (!parallel_->fromMaster(parallel_->master() && functions_->anyDue(state_))) return;
    const ParticleSet<Dim> all = halo_->gatherOnMaster(*grains_);
    const double rotational = dem_->rotationalEnergy();
    if (!parallel_->master()) return;
    RunState<Dim> state = state_;
    state.grains = &all;
    state.grainRotationalEnergy = [rotational] { return rotational; };
    functions_->execute(state);
}

template<int Dim>
void CoupledSolver<Dim>::writeOffending(const NonFiniteState& e) const
{
    // The offending particles at their positions before the failed step; the times written
    // before stay as they were.
    for (const ParticleSet<Dim>& s : sets_)
    {
        if (s.name() != e.set()) continue;
        ParticleSet<Dim> bad(s);
        std::vector<char> keep(s.size(), 0);
        for (std::size_t i : e.particles())
            if (i < keep.size()) keep[i] = 1;
        bad.keep(keep);
        const fs::path file = time_.timesDir() / "VTK" / (s.name() + "_error.vtp");
        fs::create_directories(file.parent_path());
        writeVTP(bad, file);
        std::cerr << "\nWrote the " << bad.size() << " offending particle(s) of set '" << s.name() << "' to " << file.string()
                  << "; the last time written is " << lastWritten_ << "\n";
    }
}

template<int Dim>
void CoupledSolver<Dim>::reportEnd() const
{
    std::cout << "Threads: " << threads_.summary() << '\n';
    if (halo_)
    {
        // The balance at the end: each process's grains and the ghosts it holds of the others.
        const auto counts = halo_->gatherOnMaster({std::to_string(halo_->owned()) + " + " + std::to_string(halo_->ghosts())});
        const double largest = halo_->max(double(halo_->owned())), mean = halo_->sum(double(halo_->owned())) / parallel_->size();
        std::cout << "Grains per process (own + ghosts):";
        for (const std::string& c : counts) std::cout << ' ' << c;
        std::cout << "; largest / mean " << (mean > 0 ? largest / mean : 1.0) << '\n';
    }
    if (!inlets_.empty() || !outlets_.empty())
    {
        const auto& m = water_->template field<scalar>("mass");
        std::cout << "Open boundaries: " << inlets_.massIn() << " kg in, " << outlets_.massOut() << " kg out, "
                  << std::accumulate(m.begin(), m.end(), 0.0) << " kg held (with the inlets' buffers)\n";
    }
    if (stopSignal_ && lastWritten_ == time_.timeName() && time_.timeIndex() > startIndex_)
        std::cout << "Stopped by signal " << stopSignal_ << " after writing time " << time_.timeName() << '\n';
    else if (stopSignal_) std::cout << "Stopped by signal " << stopSignal_ << " before taking a step\n";
}

template class CoupledSolver<2>;
template class CoupledSolver<3>;

}  // namespace sphdem
