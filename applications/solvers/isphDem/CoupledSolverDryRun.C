// isphDem -dryRun: the case built and checked as for a run (every dictionary, the particles of
// the start time, the function objects' settings), then its first steps taken, writing nothing,
// and what they say of the whole run: the stable step and the limit behind it, the cost of a
// step on this machine, the memory, and how long the run will take.

#include "CoupledSolver.H"
#include "primitives/NumberText.H"
#include "time/RunProgress.H"

#include <sys/resource.h>

#include <chrono>
#include <iostream>

namespace sphdem
{

namespace
{

double seconds()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

template<int Dim>
void CoupledSolver<Dim>::dryRun()
{
    // The step grows from controlDict's deltaT by at most 20% a step: steps are taken until it
    // has stopped growing for three steps (or 60 steps), so that the step reported is the run's
    // own. The first step also builds the solver's structures: the cost per step is of the others.
    std::cout << "Taking the first steps (-dryRun: nothing is written)\n\n";
    const double startTime = time_.value(), wallStart = seconds();
    double afterFirst = wallStart;
    long steps = 0, settled = 0;
    while (steps < 60 && settled < 3 && time_.loop())
    {
        const double taken = time_.deltaT();
        advanceOneStep();
        if (++steps == 1) afterFirst = seconds();
        settled = time_.deltaT() < 1.19 * taken ? settled + 1 : 0;
    }
    const double perStep = steps > 1 ? (seconds() - afterFirst) / double(steps - 1) : seconds() - wallStart;
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const double left = time_.endTime() - time_.value();
    const double stepsLeft = left > 0 ? left / time_.deltaT() : 0;
    const char* limit = "controlDict's deltaT (no water: the DEM sub-steps inside it)";
    const double stable = isph_ ? stableStep(limit) : time_.deltaT();
    std::cout << "\nDry run: " << steps << " step(s) from t = " << numberText(startTime) << " s to " << time_.timeName() << " s\n"
              << "    the stable step:     " << numberText(stable) << " s, limited by " << limit << "; the next step "
              << numberText(time_.deltaT()) << " s\n"
              << "    cost per step:       " << numberText(1e3 * perStep) << " ms (after the first, which took "
              << numberText(1e3 * (afterFirst - wallStart)) << " ms)\n"
              << "    peak memory:         " << numberText(double(usage.ru_maxrss) / 1024) << " MB\n"
              << "    to endTime " << time_.timeName(time_.endTime()) << " s: at least " << numberText(std::ceil(stepsLeft))
              << " steps, about " << formatDuration(stepsLeft * perStep)
              << " at this step (impacts and fast flow shorten the step: a lower bound)\n";
}

template void CoupledSolver<2>::dryRun();
template void CoupledSolver<3>::dryRun();

}  // namespace sphdem
