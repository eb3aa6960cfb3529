#pragma once
// The isphDem solver for one case: built from what the case contains (water and walls -> the
// ISPH solver, with a fixed porous medium as its term if constant/porosityProperties exists;
// grains -> the DEM; both -> the SPH-DEM coupling, another term of the water), then stepped.
// Water-only, grain-only and coupled cases run the same step with the parts they lack left out.
// One step, in this order (step()):
//   1. sort water and grains by cell (the step's pair lists then come in ascending index)
//   2. open boundaries: outlets remove the water that left, inlets feed theirs
//   3. the grains: with water, the coupling (porosity, loads, DEM sub-cycles, reaction); alone,
//      the DEM over the step
//   4. the water: the ISPH step, its terms updated first
//   5. the next time step from the stable limits, then the write and the function objects
// Each step runs on the number of threads ThreadTuner finds fastest on the machine as it is.
// In parallel (-parallel) each process steps its subdomain's grains, with ghosts from the others
// (DistributedGrains), and reads and writes its processor<N> directory.

#include "DistributedGrains.H"
#include "FunctionObjectList.H"
#include "global/ArgList.H"
#include "io/ParticleOutput.H"
#include "openBoundaries/Inlets.H"
#include "openBoundaries/Outlets.H"
#include "parallel/ThreadTuner.H"
#include "PorousMediumTerm.H"
#include "profiling/PhaseTimers.H"
#include "projection/EnergyGuard.H"
#include "projection/IsphSolver.H"
#include "solver/DemSolver.H"
#include "step/SphDemCoupling.H"
#include "time/Time.H"

#include <csignal>
#include <memory>
#include <vector>

namespace sphdem
{

template<int Dim>
class CoupledSolver
{
public:
    // stopSignal: set by a signal handler; at the end of the step it writes and stops.
    // `parallel`: this process's part of a run in parallel, or null.
    CoupledSolver(const ArgList& args, Time& time, PhaseTimers& timers, const volatile std::sig_atomic_t& stopSignal,
                  const class ParallelRun* parallel = nullptr);

    // Steps to the end time; a NonFiniteState leaves the offending particles in VTK/<set>_error.vtp.
    void run();

private:
    void readSets();
    void buildWater();
    void buildCoupling();
    void buildOpenBoundaries();
    void buildGrains();
    void refuseWaterInParallel() const;
    std::unique_ptr<DistributedGrains<Dim>> distributeGrains(const DemSettings<Dim>& settings) const;
    // The sets a write holds: in parallel this process's grains without their ghosts.
    const std::vector<const ParticleSet<Dim>*>& setsToWrite();
    void startOutput();
    void startFunctionObjects();
    void startEnergyGuard();

    void refuseUnsteppableStart() const;
    void refuseStepFarBelowStable(double stable) const;
    void step();
    void advanceOneStep();
    // -dryRun (CoupledSolverDryRun.C): the first steps, writing nothing, and what they say of the run.
    void dryRun();
    void sortByCell();
    void applyOpenBoundaries();
    void advanceGrains();
    void advanceWater();
    void reportWaterStep() const;
    void reportGrains() const;
    // The water's stable step and the limit that sets it (the flow, waves, viscosity, acceleration, drag).
    double stableStep(const char*& limitName) const;
    void chooseNextStep();
    void writeAndExecute();
    // In parallel the master measures, on every process's grains gathered when a function object is due.
    void executeFunctionObjects();
    void writeOffending(const class NonFiniteState& e) const;
    void reportEnd() const;

    const ArgList& args_;
    Time& time_;
    PhaseTimers& timers_;
    const volatile std::sig_atomic_t& stopSignal_;
    const class ParallelRun* parallel_;
    std::filesystem::path caseDir_;

    std::vector<ParticleSet<Dim>> sets_;
    std::vector<ParticleSet<Dim>*> walls_;
    ParticleSet<Dim>* water_ = nullptr;
    ParticleSet<Dim>* grains_ = nullptr;
    ParticleSet<Dim> wallSet_;  // every wall set joined, for the water

    IsphSettings<Dim> isphSettings_;
    std::unique_ptr<IsphSolver<Dim>> isph_;
    std::unique_ptr<PorousMediumTerm<Dim>> medium_;
    std::unique_ptr<SphDemCoupling<Dim>> coupling_;
    std::unique_ptr<DistributedGrains<Dim>> halo_;
    std::unique_ptr<DemSolver<Dim>> dem_;
    Outlets<Dim> outlets_;
    Inlets<Dim> inlets_;

    std::unique_ptr<ParticleOutput<Dim>> output_;
    std::vector<const ParticleSet<Dim>*> outputSets_;
    std::unique_ptr<ParticleSet<Dim>> ownedGrains_;        // in parallel, at a write
    std::vector<const ParticleSet<Dim>*> writtenSets_;
    std::size_t tOutput_ = 0;
    std::unique_ptr<FunctionObjectList<Dim>> functions_;
    RunState<Dim> state_;
    std::unique_ptr<EnergyGuard> energyGuard_;
    double datum_ = 0;

    double initialDeltaT_ = 0;  // the step the case asks for (a restart's first step has grown from it)
    bool warnedStep_ = false;
    const char* lastLimit_ = nullptr;  // what limited the last step (said when it changes)
    static constexpr const char* pressureSolverStateFile = "pressureSolverState";  // in the water's directory of a time
    static constexpr const char* controlDictLimit = "controlDict (maxDeltaT, or a growth of at most 20% a step)";
    bool wet_ = true;           // water left (or none was ever there)
    std::string lastWritten_;
    long startIndex_ = 0;
    ThreadTuner threads_;  // each step's thread count, from the steps' times
};

}  // namespace sphdem
