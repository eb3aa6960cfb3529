// ThreadTuner on modelled machines: step times by thread count as measured on the 2-core
// reference machine (the a/40 dam break: about 4.5 ms per step on 1 thread, 3 ms on 2 spinning
// threads alone, and ten times slower than alone on 2 threads while another run holds a core),
// with a few per cent of noise. What the user would see: the faster count is found within a few
// steps, the trials cost at most a per cent or a few of the run, and a neighbour who comes is
// noticed at once.

#include "parallel/ThreadTuner.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <random>

using namespace sphdem;

namespace
{

// Runs `steps` steps with each step's time from cost(step, threads) times a noise of +-5%;
// returns the total time. `threads`: each step's count; `chosen`: the choice after each step.
double run(ThreadTuner& tuner, long first, long steps, const std::function<double(long, int)>& cost, std::vector<int>* threads = nullptr,
           std::vector<int>* chosen = nullptr)
{
    static std::mt19937 noise(12);
    std::uniform_real_distribution<double> scatter(0.95, 1.05);
    double total = 0;
    for (long s = first; s < first + steps; ++s)
    {
        const int n = tuner.threads();
        if (threads) threads->push_back(n);
        const double t = cost(s, n) * scatter(noise);
        total += t;
        tuner.record(t);
        if (chosen) chosen->push_back(tuner.chosen());
    }
    return total;
}

// The 2-core machine, alone and with a neighbour's run on the other core.
double alone(int threads) { return threads == 2 ? 3e-3 : 4.5e-3; }
double shared(int threads) { return threads == 2 ? 30e-3 : 5e-3; }

}  // namespace

// Alone, two threads are kept; the trials on one thread cost under 1% of the run (they come
// after 2, 100, 200, ... 3200 steps, within +-25%, five steps each).
TEST(ThreadTuner, keepsAllThreadsOnAnIdleMachine)
{
    ThreadTuner tuner(2, 1);
    const long steps = 10000;
    const double total = run(tuner, 0, steps, [](long, int n) { return alone(n); });
    EXPECT_EQ(tuner.chosen(), 2);
    EXPECT_LT(total, 1.01 * double(steps) * alone(2));
    std::cout << tuner.summary() << '\n';
}

// Beside a neighbour, one thread from the first trial on (step 2): the run costs within 5% of
// one that ran on one thread throughout, where two threads throughout would cost six times more.
TEST(ThreadTuner, dropsToOneThreadBesideANeighbour)
{
    ThreadTuner tuner(2, 1);
    const long steps = 10000;
    std::vector<int> threads;
    const double total = run(tuner, 0, steps, [](long, int n) { return shared(n); }, &threads);
    EXPECT_EQ(tuner.chosen(), 1);
    EXPECT_EQ(threads[std::size_t(ThreadTuner::settleSteps + 2 * ThreadTuner::trialSteps + 1)], 1);  // settled, and the trial done
    EXPECT_LT(total, 1.05 * double(steps) * shared(1));
}

// A neighbour from step 3000 to 6000. Its coming slows the 2-thread steps tenfold, which calls a
// trial once the median of changeSteps steps shows it: on one thread within 25 steps. Its going
// is not seen on one thread (a 1-thread step beside a neighbour is barely slower on two cores),
// so the next periodic trial finds it: within the longest wait between trials.
TEST(ThreadTuner, followsANeighbourWhoComesAndGoes)
{
    ThreadTuner tuner(2, 1);
    std::vector<int> threads, chosen;
    run(tuner, 0, 12000, [](long s, int n) { return s >= 3000 && s < 6000 ? shared(n) : alone(n); }, &threads, &chosen);
    EXPECT_EQ(threads[2999], 2);
    // (until the next trial, at least 75 steps after the choice)
    for (long s = 3025; s < 3085; ++s) ASSERT_EQ(threads[std::size_t(s)], 1) << "step " << s << " on 2 threads beside the neighbour";
    const long back = 6000 + long((1 + ThreadTuner::jitter) * double(ThreadTuner::longestWait)) + 2 * ThreadTuner::trialSteps;
    for (long s = back; s < 12000; ++s) ASSERT_EQ(chosen[std::size_t(s)], 2) << "step " << s << ": 1 thread chosen, alone";
}

// Two tuned runs side by side on the 2 cores, stepping in turn: a run on 2 threads beside
// another's thread collapses, and while one run's 2 threads spin, the other's 1-thread steps
// slow twofold. Both settle on one thread each and stay there: each costs within 10% of a run
// that took one thread throughout, although each one's trials disturb the other's steps (the
// jittered waits keep their trials apart, and the change of a trial's six steps is not read as
// a change of the machine).
TEST(ThreadTuner, twoTunedRunsSideBySideSettleOnOneThreadEach)
{
    ThreadTuner a(2, 1), b(2, 2);
    const auto cost = [](int mine, int theirs) { return mine == 2 ? 30e-3 : theirs == 2 ? 10e-3 : 5e-3; };
    double totalA = 0, totalB = 0;
    std::mt19937 noise(3);
    std::uniform_real_distribution<double> scatter(0.95, 1.05);
    const long steps = 10000;
    for (long s = 0; s < steps; ++s)
    {
        const int na = a.threads(), nb = b.threads();
        const double ta = cost(na, nb) * scatter(noise), tb = cost(nb, na) * scatter(noise);
        a.record(ta), b.record(tb);
        totalA += ta, totalB += tb;
    }
    EXPECT_EQ(a.chosen(), 1);
    EXPECT_EQ(b.chosen(), 1);
    EXPECT_LT(totalA, 1.1 * double(steps) * 5e-3) << a.summary();
    EXPECT_LT(totalB, 1.1 * double(steps) * 5e-3) << b.summary();
    std::cout << a.summary() << "; " << b.summary() << '\n';
}

// More cores: halving and doubling climb to the best count. Here four threads are fastest (a
// neighbour holds the other four cores of eight; more threads collapse, fewer are slower).
TEST(ThreadTuner, climbsToTheBestCountOnMoreCores)
{
    ThreadTuner tuner(8, 1);
    std::vector<int> threads;
    run(tuner, 0, 6000, [](long, int n) { return n > 4 ? 0.1 : 0.01 / n; }, &threads);
    EXPECT_EQ(tuner.chosen(), 4);
    const long onFour = std::count(threads.begin(), threads.end(), 4);
    EXPECT_GT(double(onFour), 0.97 * double(threads.size()));
    std::cout << tuner.summary() << '\n';
}

// One thread allowed: nothing to tune.
TEST(ThreadTuner, oneThreadIsLeftAlone)
{
    ThreadTuner tuner(1, 1);
    for (int s = 0; s < 500; ++s)
    {
        EXPECT_EQ(tuner.threads(), 1);
        EXPECT_FALSE(tuner.record(1e-3 * (1 + s % 7)));
    }
    EXPECT_EQ(tuner.summary(), "1 thread for 500 steps");
}
