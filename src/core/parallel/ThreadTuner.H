#pragma once
// The number of threads for each step, chosen from the steps' own wall times, so that a run is
// fast on an idle machine and does not collapse on a shared one without the user setting
// anything. Spinning threads (OpenMP's default wait policy) are ready at once for the short
// loops of a few thousand particles, which two threads need in order to pay; but while another
// program holds a core, a thread waiting at a barrier spins through the time slice its partner
// needs, and each step becomes ten times slower (the a/40 dam break to 0.1 s: 86 s each for two
// runs side by side, 8 s alone). So the tuner watches: every so often, and at once when the steps
// become much slower or faster than at its last trial, it tries the neighbouring thread counts (half,
// double, within [1, maxThreads]) for a few steps, interleaved with the present one so that the
// machine's drift falls on both alike, and keeps the faster. A trial that changes nothing doubles
// the wait before the next one, so that trials cost little on either machine. Two tuned runs
// side by side must not judge each other's trials: the waits are jittered (the runs' trials
// drift apart), and a change of the machine is only seen in the mean of more steps than a
// trial lasts.
// The results do not depend on it: the kernels give the same bits on any number of threads.

#include <random>
#include <string>
#include <vector>

namespace sphdem
{

class ThreadTuner
{
public:
    // maxThreads: the most a step may take (OMP_NUM_THREADS, or the cores); 1: no tuning.
    // seed: of the waits' jitter (by default different in every run).
    explicit ThreadTuner(int maxThreads, unsigned seed = std::random_device{}());

    // For the next step.
    int threads() const { return trialStep_ >= 0 && trialStep_ % 2 == 0 ? candidate_ : chosen_; }
    // After it: its wall time [s]. True if the choice changed with it (for a line in the log).
    bool record(double seconds);

    int chosen() const { return chosen_; }
    // The last trial's figures: "2 threads 850 ms per step, 1 6.6 ms".
    const std::string& lastTrial() const { return lastTrial_; }
    // "2 threads for 2581 steps, 1 for 77"
    std::string summary() const;

    // Steps of each arm of a trial (their mean is compared, as the run pays it: threads that
    // collapse beside a neighbour do so in bursts, a few steps a hundred times slower between
    // normal ones, which a median would not see); settling steps before the first trial (the
    // first steps carry the setups); the wait between trials, in steps, after the first and at
    // most (each drawn within +-25% of it); the steps whose mean shows a change of the machine
    // (more than twice a trial, so that a neighbour's trial is not one), and the factor of that
    // change since the last trial that calls a trial at once; how much faster a candidate must
    // be to be chosen (steps scatter by a few per cent); how much slower than the chosen count's
    // step a candidate's step must be to end the trial at once (a collapsed step beside a
    // neighbour took 750 ms against 10).
    static constexpr int trialSteps = 5, changeSteps = 25;
    static constexpr long settleSteps = 2, firstWait = 100, longestWait = 3200;
    static constexpr double jitter = 0.25, changedBy = 1.5, fasterBy = 0.95, lostBy = 4;

private:
    void startTrial();
    void finishTrial();
    long jittered(long wait);
    static double mean(const std::vector<double>& v);

    int maxThreads_, chosen_, candidate_ = 0;
    bool tryHalfNext_ = true;   // where both neighbours exist, the trials alternate between them
    int trialStep_ = -1;        // within a trial: even steps the candidate's, odd the chosen's; -1: none
    long stepsSinceChoice_ = 0, wait_ = firstWait / 2, nextTrial_ = settleSteps;  // wait_: the wait before jitter
    std::mt19937 random_;
    double reference_ = 0;      // the chosen count's step time at the last trial (0: none yet)
    std::vector<double> recent_, candidateTimes_, chosenTimes_;
    std::vector<long> stepsAt_;  // steps run at each thread count (index: threads)
    std::string lastTrial_;
};

}  // namespace sphdem
