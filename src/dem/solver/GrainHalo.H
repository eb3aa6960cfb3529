#pragma once
// What the DEM needs from a run across processes (isphDem -parallel), without knowing how the
// processes talk: each owns the grains of its subdomain, [0, owned()) of its set, and holds copies
// (ghosts) of the other processes' grains within contact reach after them, [owned(), size). A
// pair with a ghost is evaluated on both processes from the same states, so its spring is kept
// on both; a grain that moves to another subdomain takes its springs with it.

#include "GrainPairs.H"
#include "WallContactHistory.H"
#include "particleSet/ParticleSet.H"

#include <cstdint>
#include <string>
#include <vector>

namespace sphdem
{

template<int Dim>
class GrainHalo
{
public:
    virtual ~GrainHalo() = default;

    virtual std::size_t owned() const = 0;
    bool isMaster() const { return rank() == 0; }
    virtual int rank() const = 0;

    // Drops the ghosts, then sends the grains outside this subdomain to their owners with their
    // springs (merged into the receivers' `springs` and `walls`) and their flag in `lost` (grains
    // that left the bounds, logged and waiting to be removed). Every process calls it together.
    // With `work` (per own grain), the subdomains are cut anew first if the processes' work has
    // drifted out of balance.
    virtual void migrate(ParticleSet<Dim>& grains, std::vector<char>& lost, typename GrainPairs<Dim>::Saved& springs,
                         WallContactHistory<Dim>& walls, const std::vector<double>* work) = 0;
    // Drops the ghosts and the grains of this process whose flag in `keep` is 0.
    virtual void remove(ParticleSet<Dim>& grains, const std::vector<char>& keep) = 0;
    // Appends copies of the other processes' grains within contact reach of this subdomain.
    virtual void attachGhosts(ParticleSet<Dim>& grains) = 0;

    // A per-grain array to refresh in the ghosts: `bytes` per grain from `data`.
    struct Array
    {
        void* data;
        std::size_t bytes;
    };
    // The owners' values of the arrays into their ghosts' entries.
    virtual void updateGhosts(const std::vector<Array>& arrays) = 0;

    // ---- reductions over the processes ----
    virtual double min(double v) const = 0;
    virtual double max(double v) const = 0;
    virtual double sum(double v) const = 0;
    virtual long sum(long v) const = 0;
    virtual void sum(std::vector<std::int64_t>& values) const = 0;  // element by element, in place
    // The bits set on any process (one reduction for several flags).
    virtual unsigned anyOf(unsigned bits) const = 0;
    bool any(bool v) const { return anyOf(v ? 1u : 0u) != 0; }
    // Every process's lines, in rank order, on the master (empty on the others).
    virtual std::vector<std::string> gatherOnMaster(const std::vector<std::string>& lines) const = 0;
};

}  // namespace sphdem
