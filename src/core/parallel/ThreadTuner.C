#include "ThreadTuner.H"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numeric>
#include <sstream>

namespace sphdem
{

ThreadTuner::ThreadTuner(int maxThreads, unsigned seed)
    : maxThreads_(std::max(1, maxThreads)), chosen_(maxThreads_), random_(seed), stepsAt_(std::size_t(maxThreads_) + 1, 0)
{
}

long ThreadTuner::jittered(long wait)
{
    return std::lround(double(wait) * std::uniform_real_distribution<double>(1 - jitter, 1 + jitter)(random_));
}

bool ThreadTuner::record(double seconds)
{
    ++stepsAt_[std::size_t(threads())];
    if (maxThreads_ == 1) return false;
    if (trialStep_ >= 0)
    {
        const bool candidateStep = trialStep_ % 2 == 0;
        (candidateStep ? candidateTimes_ : chosenTimes_).push_back(seconds);
        // A candidate step this much slower than the chosen count's has lost already: the
        // trial ends here rather than pay for more collapsed steps.
        const bool lost = candidateStep && reference_ > 0 && seconds > lostBy * reference_;
        if (lost) chosenTimes_.assign(1, reference_);
        if (!lost && ++trialStep_ < 2 * trialSteps) return false;
        const int before = chosen_;
        finishTrial();
        return chosen_ != before;
    }
    ++stepsSinceChoice_;
    recent_.push_back(seconds);
    if (recent_.size() > std::size_t(changeSteps)) recent_.erase(recent_.begin());
    // Much slower or faster than at the last trial: the machine changed (a neighbour came or
    // went), so a trial now, and soon again if this one keeps the count.
    const double now = recent_.size() == std::size_t(changeSteps) ? mean(recent_) : 0;
    const bool changed = reference_ > 0 && now > 0 && (now > changedBy * reference_ || now * changedBy < reference_);
    if (changed) wait_ = firstWait / 2;
    if (changed || stepsSinceChoice_ >= nextTrial_) startTrial();
    return false;
}

void ThreadTuner::startTrial()
{
    const int half = chosen_ / 2, twice = std::min(2 * chosen_, maxThreads_);
    const bool hasHalf = half >= 1, hasTwice = twice > chosen_;
    candidate_ = hasHalf && (!hasTwice || tryHalfNext_) ? half : twice;
    if (hasHalf && hasTwice) tryHalfNext_ = !tryHalfNext_;
    trialStep_ = 0;
    candidateTimes_.clear();
    chosenTimes_.clear();
}

void ThreadTuner::finishTrial()
{
    const double candidate = mean(candidateTimes_), present = mean(chosenTimes_);
    std::ostringstream os;
    os << std::setprecision(3) << chosen_ << (chosen_ == 1 ? " thread " : " threads ") << 1e3 * present << " ms per step, " << candidate_ << ' '
       << 1e3 * candidate << " ms";
    lastTrial_ = os.str();
    if (candidate < fasterBy * present)
    {
        chosen_ = candidate_;
        reference_ = candidate;
        wait_ = firstWait;
    }
    else
    {
        reference_ = present;
        wait_ = std::min(2 * wait_, longestWait);
    }
    nextTrial_ = jittered(wait_);
    trialStep_ = -1;
    stepsSinceChoice_ = 0;
    recent_.clear();
}

double ThreadTuner::mean(const std::vector<double>& v)
{
    return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
}

std::string ThreadTuner::summary() const
{
    std::ostringstream os;
    bool first = true;
    for (int n = maxThreads_; n >= 1; --n)
        if (stepsAt_[std::size_t(n)] > 0)
        {
            os << (first ? "" : ", ") << n << (first ? (n == 1 ? " thread" : " threads") : "") << " for " << stepsAt_[std::size_t(n)]
               << " steps";
            first = false;
        }
    return first ? "no steps" : os.str();
}

}  // namespace sphdem
