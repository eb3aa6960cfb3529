#pragma once
// The DEM solver: grains (spheres; disks or slab spheres in 2D) with translation and rotation,
// contacts between grains and with walls, velocity Verlet in sub-steps of t_c / N.
//
// One sub-step of length h:   v += h/2 a(n);  x += h v;  forces at (x, v);  v += h/2 a(n+1)
// with a = (F_contact + m g + F_external + beta (u_f - v)) / m, the drag beta (u_f - v) taken
// implicitly (at the new velocity) so that grains much lighter than their drag stay stable.
// Contact forces and torques are stored as grain fields, and the positions of the last
// neighbour-list build too, so a restart continues exactly as the uninterrupted run.
// Grains whose label field `fixed` is 1 (createParticles' `fixed yes;`) are held in place: a
// rubble mound of stones that give their porosity and drag to the water but do not move, and
// meet the other grains as contacts of infinite mass (as a wall would).

#include "ContactHistoryFile.H"
#include "GrainHalo.H"
#include "GrainPairs.H"
#include "DemSettings.H"
#include "WallContactHistory.H"
#include "contact/InteractionProperties.H"
#include "particleSet/ParticleSet.H"
#include "profiling/PhaseTimers.H"
#include "walls/Wall.H"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace sphdem
{

// What the fluid does to the grains over one advance (coupling); every vector is per grain and
// may be left empty.
template<int Dim>
struct GrainLoads
{
    std::vector<Vector<Dim>> force;          // [N] besides gravity and contacts (e.g. -V grad p)
    std::vector<double> dragCoefficient;     // beta [kg/s]: drag beta (u_f - v), implicit
    std::vector<Vector<Dim>> fluidVelocity;  // u_f [m/s]
    std::vector<Vector<Dim>> meanDrag;       // out: the drag averaged over the advance [N]
};

template<int Dim>
class DemSolver
{
public:
    // `grains` needs the fields d, mass and U; the solver adds omega, force, torque, nContacts
    // and verletOrigin. `historyDir` is the set's directory of the start time (its
    // contactHistory file is read if present); empty for a fresh start. With a `halo` (a run
    // across processes) the set holds this process's grains and, after them, its ghosts; every
    // statistic below is then over all processes.
    DemSolver(ParticleSet<Dim>& grains, DemSettings<Dim> settings, const Vector<Dim>& gravity,
              const std::filesystem::path& caseDir, double startTime, PhaseTimers& timers,
              const std::filesystem::path& historyDir = {}, GrainHalo<Dim>* halo = nullptr);

    // The DEM step: t_c / N (or the user's deltaT, refused above t_c / 10).
    double subStep() const;
    // Contact time of the stiffest contact, and what it is (for messages).
    double contactTime() const { return contactTime_; }

    // Advances by dt in ceil(dt / subStep) equal sub-steps, with optional fluid loads.
    void advance(double dt, GrainLoads<Dim>* loads = nullptr);
    // Sorts the grains in memory by cell (neighbours near in memory) on every sortInterval-th
    // time step: a sort forces a neighbour rebuild that carries the contact history over by id
    // (measured 46 ms for 7920 grains, 13% of a coupled step when done every step), and grains
    // move little in a few steps. By the time index, so that a restarted run sorts when the
    // uninterrupted one did. Call between advances only: per-grain loads are indexed by the
    // order at the time they were made.
    static constexpr long sortInterval = 25;
    void sortByCell(long timeIndex);

    // Grains that left the bounds during the last advances: logged to
    // postProcessing/lostGrains/<startTime>/lostGrains.dat, then removed or the run stopped, as
    // bounds { onExit; } says. advance() does it itself when it has no loads; with loads the caller
    // does it once it has used them (removal renumbers the grains).
    void removeLostGrains();

    void writeContactHistory(const std::filesystem::path& setDir) const;

    // ---- state and statistics ----
    double time() const { return time_; }
    long subStepsLastAdvance() const { return lastSubSteps_; }
    double lastSubStep() const { return lastH_; }
    std::size_t nGrainContacts() const;
    std::size_t nWallContacts() const;
    std::size_t nPairs() const { return pairs_.size(); }  // the neighbour list's candidate pairs (this process's)
    double maxOverlapRatio() const;  // largest overlap / diameter
    double maxSpeed() const;
    double translationalEnergy() const;
    double rotationalEnergy() const;
    double potentialEnergy() const;  // -m g.x
    const std::vector<std::unique_ptr<Wall<Dim>>>& walls() const { return walls_; }
    // The grains' contact force on the wall of that name, averaged over the last advance's
    // sub-steps [N; 2D per unit depth: a grain is a sphere in a slab one diameter thick]. An
    // unknown name is refused, listing the walls.
    Vector<Dim> wallLoad(const std::string& name) const;
    std::string summary() const;
    const ParticleSet<Dim>& grains() const { return grains_; }
    // This process's grains, [0, nOwned()) of the set (all of them without a halo).
    std::size_t nOwned() const { return halo_ ? halo_->owned() : grains_.size(); }

private:
    void updateDerived();
    bool parallel() const;
    void computeContactTime();
    // A new neighbour list, its springs carried over by ids: first the grains not in `keep`
    // are removed, across processes the grains move to their subdomains, then (sortFirst) they
    // are sorted by cell, and the ghosts are attached.
    void rebuildPairs(bool sortFirst, const std::vector<char>* keep = nullptr);
    // The neighbour list from positions x, with each pair's ContactBodies.
    void listPairs(const std::vector<Vector<Dim>>& x);
    void sortGrainsByCell();
    // The neighbour list of the start with the springs of the start time's contactHistory (in
    // `historyDir`, if any); `lastBuildKnown`: a restart that has the positions of the last build.
    void buildFirstPairs(const std::filesystem::path& historyDir, bool lastBuildKnown);
    // `balance`: with the work of each grain (1 + its pairs), so that the halo may cut anew.
    void migrate(typename GrainPairs<Dim>::Saved& springs, bool balance);
    void refreshGhosts();
    void dropGhostWallContacts();
    // Over the processes with a halo, as is without.
    double globalSum(double v) const { return halo_ ? halo_->sum(v) : v; }
    double globalMax(double v) const { return halo_ ? halo_->max(v) : v; }
    void evaluateForces(double h, const GrainLoads<Dim>* loads);
    void predictVelocities(double h, const GrainLoads<Dim>* loads);
    template<class L> void grainGrainForces(double h);
    template<class L> void grainWallForces(double h);
    // Contact force + gravity + the external load of grain i (not the drag).
    Vector<Dim> appliedForce(const Vector<Dim>& contact, double mass, std::size_t i, const GrainLoads<Dim>* loads) const;
    void kick(double h, GrainLoads<Dim>* loads);
    // What a drift found on this process (across processes, OR-ed by the caller).
    enum DriftFlags : unsigned { needsRebuild = 1, wentNonFinite = 2 };
    unsigned drift(double h);
    [[noreturn]] void stopOnNonFinite();
    void findLostGrains();
    bool isFixed(std::size_t i) const { return !fixed_.empty() && fixed_[i]; }
    // m_i m_j / (m_i + m_j), or the moving grain's mass against a fixed one (of either).
    double effectiveMass(const std::vector<scalar>& m, std::size_t i, std::size_t j) const;
    // Its grain-pair springs by key; its wall springs go straight into wallHistory_.
    typename GrainPairs<Dim>::Saved adoptHistory(const ContactHistoryFile<Dim>& history);
    void writeLostGrains(const std::vector<std::string>& lines) const;

    ParticleSet<Dim>& grains_;
    GrainHalo<Dim>* halo_;
    typename GrainPairs<Dim>::Saved startSprings_;  // a run across processes: the read history, until the first build
    DemSettings<Dim> settings_;
    Vector<Dim> gravity_;
    std::filesystem::path caseDir_;
    PhaseTimers& timers_;
    std::size_t tSearch_, tContacts_, tIntegrate_, tExchange_;  // (the search includes moving grains between processes)
    double time_;
    double startTime_;

    InteractionProperties grainGrain_;
    std::vector<std::unique_ptr<Wall<Dim>>> walls_;
    std::vector<InteractionProperties> grainWall_;  // per wall

    // derived per grain (recomputed after reordering or removal)
    std::vector<double> radius_, inertia_;
    std::vector<char> fixed_;  // empty: no fixed grains
    std::vector<Vector<Dim>> predictedU_;
    std::vector<Spin<Dim>> predictedOmega_;
    double maxDiameter_ = 0, skin_ = 0;
    double maxHalfSpeed_ = 0;  // largest grain speed of the last drift

    GrainPairs<Dim> pairs_;
    WallContactHistory<Dim> wallHistory_;
    std::vector<WallContact<Dim>> wallContacts_;
    std::vector<int> wallOfContact_;
    std::vector<typename WallContactHistory<Dim>::Key> wallKeys_;
    std::vector<std::size_t> wallOrder_;        // buffers kept across steps (no allocation per step)
    std::vector<Vector<Dim>> wallSprings_;
    std::vector<Vector<Dim>> wallLoadSum_, wallLoad_;  // per wall: over the sub-steps, their mean
    long wallLoadSteps_ = 0;

    double contactTime_ = 1e300;
    std::string contactTimeSource_;
    double rollingLimit_ = 1e300;
    long lastSubSteps_ = 0;
    double lastH_ = 0;
    std::vector<char> lost_;
    std::vector<std::string> lostLog_;
};

extern template class DemSolver<2>;
extern template class DemSolver<3>;

}  // namespace sphdem
