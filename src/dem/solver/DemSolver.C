#include "DemSolver.H"

#include "contact/ContactForce.H"
#include "dictionary/Dictionary.H"
#include "error/FatalError.H"
#include "error/NonFiniteState.H"
#include "fileOps/fileOps.H"
#include "parallel/WaitPolicy.H"
#include "primitives/OrderFreeSum.H"
#include "runTimeSelection/RunTimeSelection.H"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <numeric>
#include <sstream>

namespace sphdem
{

namespace fs = std::filesystem;

namespace
{
std::string str(double v)
{
    std::ostringstream os;
    os.precision(4);
    os << v;
    return os.str();
}
}  // namespace

template<int Dim>
DemSolver<Dim>::DemSolver(ParticleSet<Dim>& grains, DemSettings<Dim> settings, const Vector<Dim>& gravity,
                          const fs::path& caseDir, double startTime, PhaseTimers& timers, const fs::path& historyDir,
                          GrainHalo<Dim>* halo)
    : grains_(grains), halo_(halo), settings_(std::move(settings)), gravity_(gravity), caseDir_(caseDir), timers_(timers),
      tSearch_(timers.phase("DEM neighbour search")), tContacts_(timers.phase("DEM contacts")),
      tIntegrate_(timers.phase("DEM integration")), tExchange_(halo ? timers.phase("DEM ghost exchange") : 0), time_(startTime),
      startTime_(startTime)
{
    for (const char* f : {"d", "mass", "U"})
        if (!grains_.hasField(f))
            throw FatalError("grain set '" + grains_.name() + "' has no field '" + f + "' (made by createParticles)");
    const bool restarted = grains_.hasField("force");
    grains_.template addField<Spin<Dim>>("omega");
    grains_.template addField<Vector<Dim>>("force");
    grains_.template addField<Spin<Dim>>("torque");
    grains_.template addField<label>("nContacts");
    const bool haveOrigin = grains_.hasField("verletOrigin");
    grains_.template addField<Vector<Dim>>("verletOrigin");
    updateDerived();

    const Dictionary& dict = settings_.dict;
    // The mean mass sets the stiffness from a collision time. Its sum must not depend on the
    // grains' order in memory nor on their processes (a restart reads them sorted by cell, a
    // run across processes splits them, and a stiffness one bit off makes a run drift from the
    // serial or uninterrupted one).
    OrderFreeSum massSum;
    const auto& masses = grains_.template field<scalar>("mass");
    const std::size_t owned = nOwned();
    for (std::size_t i = 0; i < owned; ++i) massSum.add(masses[i]);
    if (halo_) halo_->sum(massSum.parts());
    const double count = globalSum(double(owned));
    const double meanMass = count == 0 ? 1 : massSum.value() / count;
    grainGrain_ = InteractionProperties::read(dict.subDict("grainGrain"), settings_.model, meanMass / 2, false);
    if (const Dictionary* w = dict.findDict("walls"))
        for (const Entry& e : w->entries())
        {
            if (!e.isDict()) throw FatalError(e.file, e.line, w->where(e.keyword()) + ": expected a wall sub-dictionary");
            walls_.push_back(Wall<Dim>::New(e.keyword(), e.dict(), caseDir_));
            Dictionary merged = dict.isDict("grainWall") ? dict.subDict("grainWall") : Dictionary("grainWall", dict.file(), &dict);
            if (walls_.back()->interaction()) merged.merge(*walls_.back()->interaction());
            if (merged.entries().empty())
                throw FatalError(dict.file(), 0, "entry 'grainWall' is missing: the walls need grainWall { restitution ...; "
                                                 "... } (globally or in the wall '" + e.keyword() + "')");
            grainWall_.push_back(InteractionProperties::read(merged, settings_.model, meanMass, true));
        }
    computeContactTime();
    if (settings_.fixedDeltaT > 0 && settings_.fixedDeltaT > contactTime_ / 10)
    {
        const Entry* e = dict.find("deltaT");
        throw FatalError(dict.file(), e->line, dict.where("deltaT") + ": " + str(settings_.fixedDeltaT)
                         + " s exceeds the safe DEM step " + str(contactTime_ / 10) + " s (a tenth of the contact time t_c = "
                         + str(contactTime_) + " s of " + contactTimeSource_ + "). Remove deltaT to take t_c / stepsPerCollision.");
    }
    if (settings_.fixedDeltaT > rollingLimit_)
        throw FatalError(dict.file(), dict.find("deltaT")->line, dict.where("deltaT") + ": " + str(settings_.fixedDeltaT)
                         + " s exceeds the stable step " + str(rollingLimit_) + " s of the viscous rolling resistance");

    buildFirstPairs(historyDir, haveOrigin && restarted);
    if (!restarted) evaluateForces(0, nullptr);
    lost_.assign(grains_.size(), 0);
}

template<int Dim>
void DemSolver<Dim>::buildFirstPairs(const fs::path& historyDir, bool lastBuildKnown)
{
    // The contact history is read while the grains are in their written order, which turns the
    // springs of an older file (see ContactHistoryFile), and restored once the pairs are built.
    const fs::path historyFile = historyDir.empty() ? fs::path() : historyDir / "contactHistory";
    ContactHistoryFile<Dim> history;
    if (!historyFile.empty() && fs::exists(historyFile))
    {
        history = ContactHistoryFile<Dim>::read(historyFile);
        history.orientByIds(grains_.id());
    }
    // A restart builds the neighbour list from the positions of the last build in the same grain
    // order, so it lists the same pairs in the same order as the uninterrupted run did. Across
    // processes the grains first go to the subdomains of this run, their springs with them.
    auto& origin = grains_.template field<Vector<Dim>>("verletOrigin");
    if (halo_)
    {
        startSprings_ = adoptHistory(history);
        rebuildPairs(true);
    }
    else if (lastBuildKnown)
    {
        const PhaseTimers::Scope s(timers_, tSearch_);
        listPairs(origin);
        pairs_.restore(adoptHistory(history), grains_.id());
    }
    else
    {
        rebuildPairs(true);
        pairs_.restore(adoptHistory(history), grains_.id());
    }
}

template<int Dim>
bool DemSolver<Dim>::parallel() const
{
    // A DEM sub-step has five parallel loops. With OMP_WAIT_POLICY=PASSIVE, as the test suite
    // runs, each wakes the sleeping threads with a futex call, which costs more than a sweep over
    // a few thousand grains (the 2100-grain collapse took 11 minutes instead of 1.5 when every
    // loop from 512 grains on was parallel); spinning threads (the default) wake at once.
    return grains_.size() > (passiveWaitPolicy() ? 8192u : 1024u);
}

template<int Dim>
void DemSolver<Dim>::updateDerived()
{
    const auto& d = grains_.template field<scalar>("d");
    const auto& m = grains_.template field<scalar>("mass");
    radius_.resize(d.size());
    inertia_.resize(d.size());
    maxDiameter_ = 0;
    for (std::size_t i = 0; i < d.size(); ++i)
    {
        radius_[i] = d[i] / 2;
        inertia_[i] = settings_.momentOfInertia(m[i], d[i]);
        maxDiameter_ = std::max(maxDiameter_, d[i]);
    }
    maxDiameter_ = globalMax(maxDiameter_);  // the skin, and so the rebuilds, the same on every process
    skin_ = settings_.neighbourSkin * maxDiameter_;
    fixed_.clear();
    if (grains_.hasField("fixed"))
    {
        const auto& fixed = grains_.template field<label>("fixed");
        fixed_.assign(fixed.begin(), fixed.end());
    }
}

template<int Dim>
double DemSolver<Dim>::effectiveMass(const std::vector<scalar>& m, std::size_t i, std::size_t j) const
{
    if (isFixed(i) != isFixed(j)) return isFixed(i) ? m[j] : m[i];
    return m[i] * m[j] / (m[i] + m[j]);
}

template<int Dim>
void DemSolver<Dim>::computeContactTime()
{
    contactTime_ = 1e300;
    rollingLimit_ = 1e300;
    const auto& m = grains_.template field<scalar>("mass");
    double mMin = 1e300, rMin = 1e300;
    const std::size_t owned = nOwned();
    for (std::size_t i = 0; i < owned; ++i) mMin = std::min(mMin, double(m[i])), rMin = std::min(rMin, radius_[i]);
    if (halo_) mMin = halo_->min(mMin), rMin = halo_->min(rMin);
    if (mMin == 1e300) return;  // no grains
    const double iMin = settings_.inertiaFactor * mMin * rMin * rMin;
    double speed = settings_.characteristicVelocity;
    if (settings_.model.normal == NormalLaw::hertz) speed = std::max(speed, 2 * maxSpeed());
    // Rotation makes the tangential effective mass smaller: m_t = m* kappa / (1 + kappa).
    const double kappa = settings_.inertiaFactor, tangentialMass = settings_.rotation ? kappa / (1 + kappa) : 1.0;
    const auto consider = [&](const InteractionProperties& p, double mEff, double rEff, double iEff, const std::string& what)
    {
        double tc;
        std::string detail;
        if (settings_.model.normal == NormalLaw::linear)
        {
            tc = linearContactTime(p.stiffness, p.dampingRatio, mEff);
            detail = what + ": k_n = " + str(p.stiffness) + " N/m, m* = " + str(mEff) + " kg";
            if (settings_.model.tangential != TangentialLaw::none)
                tc = std::min(tc, M_PI * std::sqrt(tangentialMass * mEff / (p.tangentialStiffnessRatio * p.stiffness)));
        }
        else
        {
            tc = hertzContactTime(p.effectiveYoungsModulus, rEff, mEff, speed);
            detail = what + ": E* = " + str(p.effectiveYoungsModulus) + " Pa, R* = " + str(rEff) + " m, m* = "
                   + str(mEff) + " kg at " + str(speed) + " m/s";
        }
        if (tc < contactTime_) contactTime_ = tc, contactTimeSource_ = detail;
        if (settings_.model.rolling == RollingLaw::viscous && p.rollingDamping > 0)
            rollingLimit_ = std::min(rollingLimit_, 0.5 * iEff / p.rollingDamping);
    };
    consider(grainGrain_, mMin / 2, rMin / 2, iMin / 2, "grain-grain contacts");
    for (std::size_t w = 0; w < walls_.size(); ++w)
        consider(grainWall_[w], mMin, rMin, iMin, "contacts with wall '" + walls_[w]->name() + "'");
}

template<int Dim>
double DemSolver<Dim>::subStep() const
{
    if (settings_.fixedDeltaT > 0) return settings_.fixedDeltaT;
    return std::min(contactTime_ / settings_.stepsPerCollision, rollingLimit_);
}

template<int Dim>
void DemSolver<Dim>::rebuildPairs(bool sortFirst, const std::vector<char>* keep)
{
    const PhaseTimers::Scope s(timers_, tSearch_);
    // (the springs of a read history wait here for the first build of a run across processes)
    typename GrainPairs<Dim>::Saved saved = startSprings_.keys.empty() ? pairs_.save(grains_.id()) : std::move(startSprings_);
    startSprings_ = {};
    if (keep)
    {
        if (halo_) halo_->remove(grains_, *keep);
        else grains_.keep(*keep);
        lost_.assign(grains_.size(), 0);
    }
    if (halo_) migrate(saved, sortFirst);
    if (sortFirst && grains_.size() > 1) sortGrainsByCell();
    if (halo_)
    {
        halo_->attachGhosts(grains_);
        lost_.resize(grains_.size(), 0);
    }
    if (keep || sortFirst || halo_)
    {
        wallContacts_.clear();  // they name grains by their old indices
        wallOfContact_.clear();
        updateDerived();
    }
    auto& x = grains_.position();
    listPairs(x);
    pairs_.restore(saved, grains_.id());
    grains_.template field<Vector<Dim>>("verletOrigin") = x;
}

template<int Dim>
void DemSolver<Dim>::listPairs(const std::vector<Vector<Dim>>& x)
{
    pairs_.rebuild(x, radius_, skin_, &grains_.id(), nOwned());
    const auto& m = grains_.template field<scalar>("mass");
    withContactLaws(settings_.model, [&](auto laws)
    {
        using L = decltype(laws);
        pairs_.bodies.resize(pairs_.size());
        #pragma omp parallel for schedule(static) if (parallel())
        for (std::size_t c = 0; c < pairs_.size(); ++c)
        {
            const unsigned i = pairs_.first[c], j = pairs_.second[c];
            const double rollingInertia = isFixed(i) != isFixed(j) ? inertia_[isFixed(i) ? j : i]
                                                                  : inertia_[i] * inertia_[j] / (inertia_[i] + inertia_[j]);
            pairs_.bodies[c] = contactBodies<L>(effectiveMass(m, i, j), radius_[i] * radius_[j] / (radius_[i] + radius_[j]),
                                                rollingInertia, grainGrain_);
        }
    });
}

template<int Dim>
void DemSolver<Dim>::sortGrainsByCell()
{
    const auto& x = grains_.position();
    CellList<Dim> cells;
    // Cells of 1.1 d_max whatever the skin: the memory order sets the order of the grain terms in
    // the water's sums, so a skin that changed it would change the coupled run's bits, not only
    // when the pairs are listed.
    cells.build(x, maxDiameter_ + 0.1 * maxDiameter_, enclosingDomain(x, maxDiameter_));
    const std::vector<std::size_t> order = cells.cellOrder();
    grains_.reorder(order);
    std::vector<char> lost(lost_.size());
    for (std::size_t i = 0; i < order.size() && i < lost.size(); ++i) lost[i] = lost_[order[i]];
    lost_.swap(lost);
}

template<int Dim>
void DemSolver<Dim>::migrate(typename GrainPairs<Dim>::Saved& springs, bool balance)
{
    // Lost grains move too, flagged (logged once, where they were lost; removed where they are).
    std::vector<char> lost(lost_.begin(), lost_.begin() + long(std::min(lost_.size(), nOwned())));
    // A grain's work: its integration and its pairs (each evaluated where the grain is, ghosts' too);
    // a count, so that a rerun cuts where the first run did (doc/parallel.md: neither a touching
    // pair weighed by its cost nor the measured time balanced better).
    // (Passed on every process alike: the halo's decision is a collective one.)
    const std::size_t owned = nOwned();
    std::vector<double> work(owned, 1.0);
    if (pairs_.start.size() == grains_.size() + 1)  // (none before the first build)
        for (std::size_t i = 0; i < owned; ++i) work[i] += double(pairs_.start[i + 1] - pairs_.start[i]);
    halo_->migrate(grains_, lost, springs, wallHistory_, balance ? &work : nullptr);
    lost_ = std::move(lost);
}

template<int Dim>
void DemSolver<Dim>::refreshGhosts()
{
    // The ghosts' states after the drift, with the owners' half-step and predicted velocities:
    // all the pair forces read of the other grain.
    auto& x = grains_.position();
    auto& v = grains_.template field<Vector<Dim>>("U");
    auto& w = grains_.template field<Spin<Dim>>("omega");
    halo_->updateGhosts({{x.data(), sizeof(Vector<Dim>)}, {v.data(), sizeof(Vector<Dim>)}, {w.data(), sizeof(Spin<Dim>)},
                         {predictedU_.data(), sizeof(Vector<Dim>)}, {predictedOmega_.data(), sizeof(Spin<Dim>)}});
}

template<int Dim>
void DemSolver<Dim>::sortByCell(long timeIndex)
{
    if (timeIndex % sortInterval == 0) rebuildPairs(true);
}

template<int Dim>
template<class L>
void DemSolver<Dim>::grainGrainForces(double h)
{
    const auto& x = grains_.position();
    const auto& vHalf = grains_.template field<Vector<Dim>>("U");
    const auto& wHalf = grains_.template field<Spin<Dim>>("omega");
    const auto& v = predictedU_;
    const auto& w = predictedOmega_;
    const InteractionProperties& p = grainGrain_;
    GrainPairs<Dim>& P = pairs_;
    #pragma omp parallel for schedule(static) if (parallel())
    for (std::size_t c = 0; c < P.size(); ++c)
    {
        const unsigned i = P.first[c], j = P.second[c];
        const Vector<Dim> d = x[j] - x[i];
        const double dist = d.norm(), overlap = radius_[i] + radius_[j] - dist;
        // Apart now and at the start of the step (the normal slip over the step closes at most
        // h |v_i - v_j|): no force. Pairs that separated during the step get their last impulse.
        if (dist == 0 || (overlap <= 0 && overlap + h * (vHalf[i] - vHalf[j]).norm() <= 0))
        {
            P.spring[c].setZero();
            P.force[c].setZero();
            P.torqueFirst[c] = P.torqueSecond[c] = zeroSpin<Dim>();
            P.touching[c] = 0;
            continue;
        }
        const Vector<Dim> n = d / dist;
        ContactGeometry<Dim> g;
        g.normal = n;
        g.overlap = overlap;
        g.relativeVelocity = v[i] - v[j] + cross(w[i], Vector<Dim>(radius_[i] * n)) + cross(w[j], Vector<Dim>(radius_[j] * n));
        g.slipVelocity = vHalf[i] - vHalf[j] + cross(wHalf[i], Vector<Dim>(radius_[i] * n))
                       + cross(wHalf[j], Vector<Dim>(radius_[j] * n));
        if constexpr (L::rolling != RollingLaw::none) g.relativeSpin = twistFree(Spin<Dim>(w[i] - w[j]), n);
        g.bodies = P.bodies[c];
        const ContactForce<Dim> f = contactForce<L>(g, p, P.spring[c], h);
        P.force[c] = f.force;
        P.torqueFirst[c] = cross(Vector<Dim>(radius_[i] * n), f.tangential) + f.rollingTorque;
        P.torqueSecond[c] = cross(Vector<Dim>(radius_[j] * n), f.tangential) - f.rollingTorque;
        P.touching[c] = overlap > 0;
    }
    auto& F = grains_.template field<Vector<Dim>>("force");
    auto& T = grains_.template field<Spin<Dim>>("torque");
    auto& nc = grains_.template field<label>("nContacts");
    #pragma omp parallel for schedule(static) if (parallel())
    for (std::size_t g = 0; g < grains_.size(); ++g)
    {
        Vector<Dim> f = Vector<Dim>::Zero();
        Spin<Dim> t = zeroSpin<Dim>();
        label count = 0;
        for (std::size_t k = P.start[g]; k < P.start[g + 1]; ++k)
        {
            // Pairs apart carry zero, or the last impulse of a contact that ended in this step.
            const std::size_t c = P.entries[k] / 2;
            if (P.touching[c]) ++count;
            if (P.entries[k] % 2 == 0) f += P.force[c], t += P.torqueFirst[c];
            else f -= P.force[c], t += P.torqueSecond[c];
        }
        F[g] = f;
        T[g] = t;
        nc[g] = count;
    }
}

template<int Dim>
template<class L>
void DemSolver<Dim>::grainWallForces(double h)
{
    wallContacts_.clear();
    wallOfContact_.clear();
    for (std::size_t w = 0; w < walls_.size(); ++w)
    {
        walls_[w]->collect(grains_.position(), radius_, time_, h * (maxHalfSpeed_ + walls_[w]->velocity(time_).norm()), wallContacts_);
        wallOfContact_.resize(wallContacts_.size(), int(w));
    }
    if (halo_) dropGhostWallContacts();
    const auto& ids = grains_.id();
    const std::size_t nc = wallContacts_.size();
    std::vector<std::size_t>& order = wallOrder_;
    order.resize(nc);
    std::iota(order.begin(), order.end(), 0);
    const auto keyOf = [&](std::size_t c) -> typename WallContactHistory<Dim>::Key
    { return {ids[wallContacts_[c].grain], wallOfContact_[c], wallContacts_[c].feature}; };
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return keyOf(a) < keyOf(b); });
    wallKeys_.resize(nc);
    for (std::size_t k = 0; k < nc; ++k) wallKeys_[k] = keyOf(order[k]);
    std::vector<Vector<Dim>>& springs = wallSprings_;
    wallHistory_.lookup(wallKeys_, springs);

    const auto& vHalf = grains_.template field<Vector<Dim>>("U");
    const auto& wHalf = grains_.template field<Spin<Dim>>("omega");
    const auto& v = predictedU_;
    const auto& w = predictedOmega_;
    const auto& m = grains_.template field<scalar>("mass");
    auto& F = grains_.template field<Vector<Dim>>("force");
    auto& T = grains_.template field<Spin<Dim>>("torque");
    auto& count = grains_.template field<label>("nContacts");
    for (std::size_t k = 0; k < nc; ++k)
    {
        const WallContact<Dim>& c = wallContacts_[order[k]];
        const int wall = wallOfContact_[order[k]];
        const unsigned i = c.grain;
        ContactGeometry<Dim> g;
        g.normal = c.normal;
        g.overlap = c.overlap;
        const Vector<Dim> arm = radius_[i] * c.normal, wallVelocity = walls_[wall]->velocity(time_);
        g.relativeVelocity = v[i] + cross(w[i], arm) - wallVelocity;
        g.slipVelocity = vHalf[i] + cross(wHalf[i], arm) - wallVelocity;
        if constexpr (L::rolling != RollingLaw::none) g.relativeSpin = twistFree(w[i], c.normal);
        g.bodies = contactBodies<L>(m[i], radius_[i], inertia_[i], grainWall_[wall]);
        const ContactForce<Dim> f = contactForce<L>(g, grainWall_[wall], springs[k], h);
        F[i] += f.force;
        T[i] += cross(arm, f.tangential) + f.rollingTorque;
        if (c.overlap > 0) ++count[i];
        // (a held stone's push is taken by what holds it, not by the wall)
        if (!wallLoadSum_.empty() && !isFixed(i)) wallLoadSum_[std::size_t(wall)] -= Dim == 2 ? Vector<Dim>(f.force / (2 * radius_[i])) : f.force;
    }
    if (!wallLoadSum_.empty()) ++wallLoadSteps_;
    wallHistory_.store(wallKeys_, springs);
}

template<int Dim>
void DemSolver<Dim>::dropGhostWallContacts()
{
    // A ghost's wall contacts are its owner's.
    const std::size_t owned = nOwned();
    std::size_t kept = 0;
    for (std::size_t c = 0; c < wallContacts_.size(); ++c)
        if (wallContacts_[c].grain < owned)
        {
            wallContacts_[kept] = wallContacts_[c];
            wallOfContact_[kept++] = wallOfContact_[c];
        }
    wallContacts_.resize(kept);
    wallOfContact_.resize(kept);
}

template<int Dim>
void DemSolver<Dim>::evaluateForces(double h, const GrainLoads<Dim>* loads)
{
    if (halo_)
    {
        // The pair forces read the other grain's predicted velocity: the ghosts' come from their owners.
        timers_.time(tContacts_, [&] { predictVelocities(h, loads); });
        timers_.time(tExchange_, [&] { refreshGhosts(); });
    }
    const PhaseTimers::Scope s(timers_, tContacts_);
    if (!halo_) predictVelocities(h, loads);
    withContactLaws(settings_.model, [&](auto laws)
    {
        using L = decltype(laws);
        grainGrainForces<L>(h);
        grainWallForces<L>(h);
    });
    if (!settings_.rotation) std::fill(grains_.template field<Spin<Dim>>("torque").begin(),
                                       grains_.template field<Spin<Dim>>("torque").end(), zeroSpin<Dim>());
}

template<int Dim>
Vector<Dim> DemSolver<Dim>::appliedForce(const Vector<Dim>& contact, double mass, std::size_t i,
                                         const GrainLoads<Dim>* loads) const
{
    Vector<Dim> f = contact + mass * gravity_;
    if (loads && !loads->force.empty()) f += loads->force[i];
    return f;
}

template<int Dim>
void DemSolver<Dim>::predictVelocities(double h, const GrainLoads<Dim>* loads)
{
    // The dashpots need the velocity at the new time level, which the second half-kick has not
    // made yet: predict it with the last forces (v(n+1/2) + h/2 a(n)). Damping taken at the
    // half-step velocity instead lags by h/2 and makes e = 0.1 come out 6% low at t_c/50.
    const auto& v = grains_.template field<Vector<Dim>>("U");
    const auto& w = grains_.template field<Spin<Dim>>("omega");
    const auto& m = grains_.template field<scalar>("mass");
    const auto& F = grains_.template field<Vector<Dim>>("force");
    const auto& T = grains_.template field<Spin<Dim>>("torque");
    predictedU_.resize(v.size());
    predictedOmega_.resize(w.size());
    const bool drag = loads && !loads->dragCoefficient.empty();
    #pragma omp parallel for schedule(static) if (parallel())
    for (std::size_t i = 0; i < v.size(); ++i)
    {
        if (isFixed(i))
        {
            predictedU_[i].setZero();
            predictedOmega_[i] = zeroSpin<Dim>();
            continue;
        }
        Vector<Dim> f = appliedForce(F[i], m[i], i, loads);
        if (drag) f += loads->dragCoefficient[i] * (loads->fluidVelocity[i] - v[i]);
        predictedU_[i] = v[i] + h / (2 * m[i]) * f;
        predictedOmega_[i] = settings_.rotation ? Spin<Dim>(w[i] + h / (2 * inertia_[i]) * T[i]) : w[i];
    }
}

template<int Dim>
void DemSolver<Dim>::kick(double h, GrainLoads<Dim>* loads)
{
    auto& v = grains_.template field<Vector<Dim>>("U");
    auto& w = grains_.template field<Spin<Dim>>("omega");
    const auto& m = grains_.template field<scalar>("mass");
    const auto& F = grains_.template field<Vector<Dim>>("force");
    const auto& T = grains_.template field<Spin<Dim>>("torque");
    const bool drag = loads && !loads->dragCoefficient.empty();
    const std::size_t n = nOwned();  // the ghosts' velocities come from their owners
    #pragma omp parallel for schedule(static) if (parallel())
    for (std::size_t i = 0; i < n; ++i)
    {
        if (isFixed(i))
        {
            // Held: still, but the water's drag on it counts (the fluid feels the stone).
            v[i].setZero();
            w[i] = zeroSpin<Dim>();
            if (drag) loads->meanDrag[i] += h * loads->dragCoefficient[i] * loads->fluidVelocity[i];
            continue;
        }
        const Vector<Dim> f = appliedForce(F[i], m[i], i, loads);
        if (drag)
        {
            // v' = v + h (f + beta (u - v')) / m, solved for v'.
            const double beta = loads->dragCoefficient[i];
            const Vector<Dim>& u = loads->fluidVelocity[i];
            v[i] = (v[i] + h / m[i] * (f + beta * u)) / (1 + h * beta / m[i]);
            loads->meanDrag[i] += h * beta * (u - v[i]);
        }
        else v[i] += h / m[i] * f;
        if (settings_.rotation) w[i] += h / inertia_[i] * T[i];
    }
}

template<int Dim>
unsigned DemSolver<Dim>::drift(double h)
{
    auto& x = grains_.position();
    const auto& v = grains_.template field<Vector<Dim>>("U");
    const auto& origin = grains_.template field<Vector<Dim>>("verletOrigin");
    double maxMove2 = 0, maxSpeed2 = 0;
    long nonFinite = 0;  // counted apart: std::max drops a NaN
    const std::size_t n = nOwned();
    #pragma omp parallel for schedule(static) reduction(max : maxMove2, maxSpeed2) reduction(+ : nonFinite) if (parallel())
    for (std::size_t i = 0; i < n; ++i)
    {
        x[i] += h * v[i];
        const double move2 = (x[i] - origin[i]).squaredNorm();
        maxMove2 = std::max(maxMove2, move2);
        maxSpeed2 = std::max(maxSpeed2, v[i].squaredNorm());
        if (!std::isfinite(move2)) ++nonFinite;
    }
    maxHalfSpeed_ = std::sqrt(maxSpeed2);
    // (across processes the caller stops them all together if one has bad grains)
    if (nonFinite > 0 || !std::isfinite(maxMove2))
    {
        if (!halo_) stopOnNonFinite();
        return wentNonFinite;
    }
    if (settings_.bounded) findLostGrains();
    // Rebuild when a grain may have moved into a pair not listed (half the skin each way).
    return 4 * maxMove2 > skin_ * skin_ ? needsRebuild : 0u;
}

template<int Dim>
void DemSolver<Dim>::stopOnNonFinite()
{
    // The grains that went bad are put back where the last neighbour-list build saw them (finite,
    // within the skin of where they were), for the error snapshot; every process stops, the one
    // with the bad grains saying which.
    auto& x = grains_.position();
    const auto& origin = grains_.template field<Vector<Dim>>("verletOrigin");
    std::string ids;
    std::vector<std::size_t> bad;
    const std::size_t owned = nOwned();
    for (std::size_t i = 0; i < owned; ++i)
        if (!std::isfinite((x[i] - origin[i]).squaredNorm()))
        {
            if (ids.size() < 200) ids += " " + std::to_string(grains_.id()[i]);
            bad.push_back(i);
            x[i] = origin[i];
        }
    throw NonFiniteState("DEM: " + std::to_string(bad.size()) + " grain position(s) of set '" + grains_.name()
                         + "' became NaN or infinite (or moved by more than 1e150 m) at t = " + str(time_) + " (grain ids" + ids
                         + "): the contact parameters or loads are unstable", grains_.name(), bad);
}

template<int Dim>
void DemSolver<Dim>::findLostGrains()
{
    const auto& x = grains_.position();
    const auto& v = grains_.template field<Vector<Dim>>("U");
    const std::size_t owned = nOwned();
    for (std::size_t i = 0; i < owned; ++i)
    {
        if (lost_[i]) continue;
        if ((x[i].array() >= settings_.boundsMin.array()).all() && (x[i].array() <= settings_.boundsMax.array()).all()) continue;
        lost_[i] = 1;
        std::ostringstream os;
        os.precision(9);
        os << time_ << ' ' << grains_.id()[i];
        for (int k = 0; k < Dim; ++k) os << ' ' << x[i][k];
        for (int k = 0; k < Dim; ++k) os << ' ' << v[i][k];
        lostLog_.push_back(os.str());
    }
}

template<int Dim>
void DemSolver<Dim>::writeLostGrains(const std::vector<std::string>& lines) const
{
    std::ostringstream startName;  // the start time as OpenFOAM names time directories
    startName << startTime_;
    const fs::path dir = caseDir_ / "postProcessing" / "lostGrains" / startName.str();
    fs::create_directories(dir);
    const fs::path file = dir / "lostGrains.dat";
    const bool fresh = !fs::exists(file);
    std::ofstream os(file, std::ios::app);
    if (fresh) os << "# grains that left the bounds of constant/demProperties\n# time id x y" << (Dim == 3 ? " z" : "")
                  << " Ux Uy" << (Dim == 3 ? " Uz" : "") << '\n';
    for (const std::string& line : lines) os << line << '\n';
}

template<int Dim>
void DemSolver<Dim>::removeLostGrains()
{
    // Across processes every one takes part: the master logs the lines of all, and the removal
    // rebuilds the ghosts.
    const long n = halo_ ? halo_->sum(long(lostLog_.size())) : long(lostLog_.size());
    if (n == 0) return;
    const std::vector<std::string> lines = halo_ ? halo_->gatherOnMaster(lostLog_) : lostLog_;
    if (!halo_ || halo_->isMaster()) writeLostGrains(lines);
    std::string ids;
    for (std::size_t k = 0; k < lines.size() && k < 20; ++k)
    {
        std::istringstream line(lines[k]);
        double t;
        label id;
        line >> t >> id;
        ids += " " + std::to_string(id);
    }
    if (n > 20) ids += " ...";
    lostLog_.clear();
    std::ostringstream startName;
    startName << startTime_;
    const std::string file = (caseDir_ / "postProcessing" / "lostGrains" / startName.str() / "lostGrains.dat").string();
    if (settings_.onExit == LostGrainAction::stop)
        throw FatalError(settings_.dict.file(), settings_.dict.findDict("bounds")->line(),
                         std::to_string(n) + " grain(s) left the bounds (ids" + ids + ", listed in " + file
                             + "); bounds { onExit stop; } stops the run (onExit remove takes them out instead)");
    std::vector<char> keep(grains_.size());
    for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = !lost_[i];
    rebuildPairs(false, &keep);
    std::cout << "DEM: removed " << n << " grain(s) that left the bounds (ids" << ids << "), "
              << long(globalSum(double(nOwned()))) << " left\n";
}

template<int Dim>
void DemSolver<Dim>::advance(double dt, GrainLoads<Dim>* loads)
{
    if (settings_.model.normal == NormalLaw::hertz) computeContactTime();
    if (loads && !loads->dragCoefficient.empty()) loads->meanDrag.assign(grains_.size(), Vector<Dim>::Zero());
    if (globalSum(double(nOwned())) == 0)  // (a process without grains of its own still takes the sub-steps)
    {
        time_ += dt;
        lastSubSteps_ = 0;
        wallLoad_.assign(walls_.size(), Vector<Dim>::Zero());  // no grains, no load
        return;
    }
    const long n = std::max(1L, long(std::ceil(dt / subStep() * (1 - 1e-12))));
    const double h = dt / double(n);
    const double t0 = time_;
    wallLoadSum_.assign(walls_.size(), Vector<Dim>::Zero());
    wallLoadSteps_ = 0;
    for (long s = 0; s < n; ++s)
    {
        unsigned flags;
        {
            const PhaseTimers::Scope t(timers_, tIntegrate_);
            kick(h / 2, loads);
            flags = drift(h);
        }
        if (halo_)
        {
            const PhaseTimers::Scope t(timers_, tExchange_);  // (where a process waits for the others)
            flags = halo_->anyOf(flags);
            if (flags & wentNonFinite) stopOnNonFinite();
        }
        if (flags & needsRebuild) rebuildPairs(false);
        time_ = t0 + double(s + 1) * h;
        evaluateForces(h, loads);
        const PhaseTimers::Scope t(timers_, tIntegrate_);
        kick(h / 2, loads);
    }
    time_ = t0 + dt;
    wallLoad_ = wallLoadSum_;
    for (auto& f : wallLoad_) f /= double(std::max(1L, wallLoadSteps_));
    if (halo_)
        for (auto& f : wallLoad_)
            for (int k = 0; k < Dim; ++k) f[k] = halo_->sum(f[k]);
    wallLoadSum_.clear();
    if (loads && !loads->dragCoefficient.empty())
        for (auto& f : loads->meanDrag) f /= dt;
    lastSubSteps_ = n;
    lastH_ = h;
    if (!loads) removeLostGrains();
}

template<int Dim>
Vector<Dim> DemSolver<Dim>::wallLoad(const std::string& name) const
{
    std::vector<std::string> names;
    for (std::size_t w = 0; w < walls_.size(); ++w)
    {
        if (walls_[w]->name() == name) return w < wallLoad_.size() ? wallLoad_[w] : Vector<Dim>::Zero();
        names.push_back(walls_[w]->name());
    }
    throw FatalError("the DEM has no wall '" + name + "' (constant/demProperties walls: " + listNames(names) + ")");
}

template<int Dim>
std::size_t DemSolver<Dim>::nWallContacts() const
{
    return std::size_t(globalSum(double(std::count_if(wallContacts_.begin(), wallContacts_.end(), [](const auto& c) { return c.overlap > 0; }))));
}

template<int Dim>
std::size_t DemSolver<Dim>::nGrainContacts() const
{
    // A pair with a ghost is counted by the process of its lower-id grain (its `first`).
    std::size_t n = 0;
    const std::size_t owned = nOwned();
    for (std::size_t c = 0; c < pairs_.size(); ++c) n += pairs_.touching[c] && pairs_.first[c] < owned;
    return std::size_t(globalSum(double(n)));
}

template<int Dim>
double DemSolver<Dim>::maxOverlapRatio() const
{
    const auto& x = grains_.position();
    double worst = 0;
    for (std::size_t c = 0; c < pairs_.size(); ++c)
    {
        const unsigned i = pairs_.first[c], j = pairs_.second[c];
        const double overlap = radius_[i] + radius_[j] - (x[i] - x[j]).norm();
        worst = std::max(worst, overlap / (radius_[i] + radius_[j]));
    }
    for (const auto& c : wallContacts_) worst = std::max(worst, c.overlap / (2 * radius_[c.grain]));
    return globalMax(worst);
}

template<int Dim>
double DemSolver<Dim>::maxSpeed() const
{
    const auto& v = grains_.template field<Vector<Dim>>("U");
    double s = 0;
    const std::size_t owned = nOwned();
    for (std::size_t i = 0; i < owned; ++i) s = std::max(s, v[i].norm());
    return globalMax(s);
}

template<int Dim>
double DemSolver<Dim>::translationalEnergy() const
{
    const auto& v = grains_.template field<Vector<Dim>>("U");
    const auto& m = grains_.template field<scalar>("mass");
    double e = 0;
    const std::size_t owned = nOwned();
    for (std::size_t i = 0; i < owned; ++i) e += 0.5 * m[i] * v[i].squaredNorm();
    return globalSum(e);
}

template<int Dim>
double DemSolver<Dim>::rotationalEnergy() const
{
    const auto& w = grains_.template field<Spin<Dim>>("omega");
    double e = 0;
    const std::size_t owned = nOwned();
    for (std::size_t i = 0; i < owned; ++i) e += 0.5 * inertia_[i] * spinNorm(w[i]) * spinNorm(w[i]);
    return globalSum(e);
}

template<int Dim>
double DemSolver<Dim>::potentialEnergy() const
{
    const auto& x = grains_.position();
    const auto& m = grains_.template field<scalar>("mass");
    double e = 0;
    const std::size_t owned = nOwned();
    for (std::size_t i = 0; i < owned; ++i) e -= m[i] * gravity_.dot(x[i]);
    return globalSum(e);
}

template<int Dim>
std::string DemSolver<Dim>::summary() const
{
    std::ostringstream os;
    os << "DEM: " << long(globalSum(double(nOwned()))) << " grains (d " << str(maxDiameter_) << " m max), " << walls_.size() << " walls; "
       << settings_.model.describe() << "\n  contact time t_c = " << str(contactTime_) << " s (" << contactTimeSource_
       << "), sub-step " << str(subStep()) << " s" << (settings_.fixedDeltaT > 0 ? " (deltaT of demProperties)" : "")
       << "\n  grain-grain: e " << grainGrain_.restitution << ", mu " << grainGrain_.friction;
    if (settings_.model.normal == NormalLaw::linear) os << ", k_n " << str(grainGrain_.stiffness) << " N/m";
    for (std::size_t w = 0; w < walls_.size(); ++w)
        os << "\n  wall " << walls_[w]->name() << ": " << walls_[w]->describe() << "; e " << grainWall_[w].restitution
           << ", mu " << grainWall_[w].friction;
    return os.str();
}

template<int Dim>
void DemSolver<Dim>::writeContactHistory(const fs::path& setDir) const
{
    const auto saved = pairs_.save(grains_.id(), nOwned());  // (two ghosts' pair is written by their owners)
    ContactHistoryFile<Dim> file;
    for (std::size_t k = 0; k < saved.keys.size(); ++k)
        file.grainPairs.push_back({label(saved.keys[k] >> 32), label(saved.keys[k] & 0xffffffffu)});
    file.grainPairSprings = saved.springs;
    for (const auto& [id, wall, feature] : wallHistory_.keys) file.wallContacts.push_back({id, label(wall), label(feature)});
    file.wallContactSprings = wallHistory_.springs;
    file.write(setDir / "contactHistory");
}

template<int Dim>
typename GrainPairs<Dim>::Saved DemSolver<Dim>::adoptHistory(const ContactHistoryFile<Dim>& file)
{
    // Merged into an empty history: sorted by key, as a decomposed run's pieces need to be.
    ContactHistoryFile<Dim> history;
    history.merge(file);
    typename GrainPairs<Dim>::Saved saved;
    for (const auto& [a, b] : history.grainPairs) saved.keys.push_back(GrainPairs<Dim>::key(a, b));
    saved.springs = history.grainPairSprings;
    std::vector<typename WallContactHistory<Dim>::Key> keys;
    for (const auto& [id, wall, feature] : history.wallContacts) keys.emplace_back(id, int(wall), long(feature));
    wallHistory_.store(keys, history.wallContactSprings);
    return saved;
}

template class DemSolver<2>;
template class DemSolver<3>;

}  // namespace sphdem
