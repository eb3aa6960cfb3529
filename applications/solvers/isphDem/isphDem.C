// isphDem: the sphdem solver. It reads the particle sets of the start time and builds only what
// the case contains (CoupledSolver.H): water and walls -> the stabilized ISPH solver (with a
// fixed porous medium if constant/porosityProperties and constant/porosityField exist); grains ->
// the DEM solver, sub-stepped inside each time step; water and grains -> both, coupled by the
// transmissive drag model (constant/couplingProperties). OpenFOAM-like log; wall time per phase
// at the end.

#include "CoupledSolver.H"
#include "ParallelRun.H"
#include "error/FatalError.H"
#include "error/NonFiniteState.H"
#include "global/ArgList.H"
#include "io/ParticleOutput.H"
#include "profiling/PhaseTimers.H"
#include "time/Time.H"

#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>

using namespace sphdem;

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

}  // namespace

int main(int argc, char** argv)
{
    std::unique_ptr<ParallelRun> parallel;
    try
    {
        ArgList args("isphDem", "Stabilized ISPH water solver with DEM grains (SPH-DEM, transmissive drag model).");
        args.addBoolOption("dryRun", "Check the case: build it, take its first steps writing nothing, and report the stable step, "
                                     "the cost per step, the memory and the run's length (as OpenFOAM's -dry-run)");
        args.addBoolOption("parallel", "Run in parallel on the case decomposePar decomposed, one process per processor<N> "
                                       "directory: mpirun -np N isphDem -parallel (grain-only cases so far)");
        args.addNote("Reads the particle sets of the start time (made by createParticles) and the case\n"
                     "dictionaries; writes time directories and VTK/<set>.pvd. SIGTERM or SIGINT write the\n"
                     "current time and stop cleanly (a second one stops at once).");
        if (!args.parse(argc, argv)) return 0;
        // From the start, so that a signal during the set-up is not fatal: the first step writes and stops.
        std::signal(SIGTERM, onSignal);
        std::signal(SIGINT, onSignal);
        if (args.found("parallel")) parallel = std::make_unique<ParallelRun>(args.caseDir());
        args.printBanner(std::cout, parallel ? parallel->size() : 1);
        if (parallel) parallel->describe(std::cout);
        const auto start = std::chrono::steady_clock::now();
        PhaseTimers timers;
        Time time(args.caseDir(), parallel ? parallel->processorDir() : std::filesystem::path());
        if (parallel)
        {
            parallel->checkSameStart(time.value(), time.timeName());
            time.setMasterDecides([&parallel](bool mine) { return parallel->fromMaster(mine); });
        }
        std::cout << "Create time\n\nStarting from time " << time.timeName() << "\n\n";
        if (timeDirectoryDimension(time.timePath()) == 2) CoupledSolver<2>(args, time, timers, stopSignal, parallel.get()).run();
        else CoupledSolver<3>(args, time, timers, stopSignal, parallel.get()).run();
        timers.report(std::cout, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        if (parallel) parallel->reportPhases(std::cout, timers);
        std::cout << "\nEnd\n";
        return 0;
    }
    catch (const std::exception& e)
    {
        const int code = reportFatalError(e);
        if (parallel) parallel->abort(code, dynamic_cast<const NonFiniteState*>(&e) != nullptr);
        return code;
    }
}
