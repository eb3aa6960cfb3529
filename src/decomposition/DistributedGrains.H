#pragma once
// The grains of a run across processes (isphDem -parallel): Zoltan's subdomains, one per
// process, partitioned from the grains of the start time with the weights of
// system/decomposeParDict, and again from their work (pairs) when it drifts out of balance
// (maxImbalance); grains that leave their subdomain move to its owner at the
// DEM's neighbour-list rebuilds with every field and their springs; each process receives as
// ghosts the grains within `reach` (the DEM's pair reach, d_max (1 + neighbourSkin)) of its
// subdomain, whose states are refreshed every sub-step along the exchange plan of the rebuild.

#include "DecompositionSettings.H"
#include "ZoltanExchange.H"
#include "ZoltanPartition.H"
#include "solver/GrainHalo.H"

#include <memory>

namespace sphdem
{

template<int Dim>
class DistributedGrains : public GrainHalo<Dim>
{
public:
    // `owned`: the grains this process read; `weight`: a grain's work (decomposeParDict weights).
    DistributedGrains(const DecompositionSettings& settings, std::size_t owned, double weight);
    // The ghost layer's width; every process gives the same.
    void setReach(double reach) { reach_ = reach; }
    double reach() const { return reach_; }
    std::size_t ghosts() const { return ghosts_; }

    std::size_t owned() const override { return owned_; }
    int rank() const override { return rank_; }
    void migrate(ParticleSet<Dim>& grains, std::vector<char>& lost, typename GrainPairs<Dim>::Saved& springs,
                 WallContactHistory<Dim>& walls, const std::vector<double>* work) override;
    void remove(ParticleSet<Dim>& grains, const std::vector<char>& keep) override;
    void attachGhosts(ParticleSet<Dim>& grains) override;
    void updateGhosts(const std::vector<typename GrainHalo<Dim>::Array>& arrays) override;

    double min(double v) const override;
    double max(double v) const override;
    double sum(double v) const override;
    long sum(long v) const override;
    void sum(std::vector<std::int64_t>& values) const override;
    unsigned anyOf(unsigned bits) const override;
    std::vector<std::string> gatherOnMaster(const std::vector<std::string>& lines) const override;
    // Every process's own grains of `grains`, by id, on the master (empty on the others), for
    // what measures them all at once (the function objects).
    ParticleSet<Dim> gatherOnMaster(const ParticleSet<Dim>& grains) const;

private:
    void dropGhosts(ParticleSet<Dim>& grains) const;
    // Cuts anew from the grains' positions and work when the busiest process has more than
    // (1 + maxImbalance) times the mean (and at the first call, by the grains' weight).
    void partitionIfUnbalanced(const std::vector<Vector<Dim>>& x, const std::vector<double>* work);
    // The springs of the grains that leave, to their new owners; the ones of the grains that
    // arrive replace what this process kept of them.
    void moveSprings(const std::vector<label>& leaving, const std::vector<int>& to, const std::vector<label>& arrived,
                     typename GrainPairs<Dim>::Saved& springs, WallContactHistory<Dim>& walls) const;

    ZoltanRegions<Dim> regions_;
    double weight_, maxImbalance_;
    std::size_t owned_;
    int rank_ = 0, size_ = 1;
    double reach_ = 0;
    std::vector<std::size_t> sources_;       // own grains copied as ghosts, in the plan's order
    std::unique_ptr<ZoltanExchange> plan_;   // where those copies go
    std::size_t ghosts_ = 0;
    std::vector<char> send_, receive_;       // kept across sub-steps
};

extern template class DistributedGrains<2>;
extern template class DistributedGrains<3>;

}  // namespace sphdem
