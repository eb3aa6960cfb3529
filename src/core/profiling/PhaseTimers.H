#pragma once
// Wall time per phase of a run (neighbour search, pressure solve, DEM, output, ...), reported as a
// table at the end of every program: users see what a run costs and where.

#include <chrono>
#include <iosfwd>
#include <string>
#include <vector>

namespace sphdem
{

class PhaseTimers
{
public:
    using Clock = std::chrono::steady_clock;

    // Index of a phase (created on first use); keep the index to avoid lookups in the time loop.
    std::size_t phase(const std::string& name);
    void add(std::size_t phase, double seconds) { phases_[phase].seconds += seconds, ++phases_[phase].calls; }
    double seconds(const std::string& name) const;
    // The phases in the order they were created (the same on every process of a run in parallel).
    std::size_t size() const { return phases_.size(); }
    const std::string& name(std::size_t phase) const { return phases_[phase].name; }
    double secondsOf(std::size_t phase) const { return phases_[phase].seconds; }
    long callsOf(std::size_t phase) const { return phases_[phase].calls; }

    // Table of phases with seconds, share of the total and calls; `total` is the run's wall time.
    void report(std::ostream& os, double total) const;

    // Adds the lifetime of the scope to a phase.
    class Scope
    {
    public:
        Scope(PhaseTimers& timers, std::size_t phase) : timers_(timers), phase_(phase), start_(Clock::now()) {}
        ~Scope() { timers_.add(phase_, std::chrono::duration<double>(Clock::now() - start_).count()); }
        Scope(const Scope&) = delete;
        Scope& operator=(const Scope&) = delete;

    private:
        PhaseTimers& timers_;
        std::size_t phase_;
        Clock::time_point start_;
    };

    // Runs work() and adds its wall time to a phase.
    template<class Work>
    void time(std::size_t phase, Work&& work)
    {
        Scope s(*this, phase);
        work();
    }

private:
    struct Phase
    {
        std::string name;
        double seconds = 0;
        long calls = 0;
    };
    std::vector<Phase> phases_;
};

}  // namespace sphdem
