#include "IsphSolver.H"
#include "IsphConstants.H"
#include "particleSet/ParticleVolume.H"
#include "error/FatalError.H"
#include "error/NonFiniteState.H"
#include "kernels/LatticeSums.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace sphdem
{

namespace
{
// Number density of an undisturbed lattice at spacing dx: the bulk reference n0.
template<int Dim, class Kernel>
double latticeNumberDensity(const Kernel& kernel, double dx, double support)
{
    double n = 0;
    forEachLatticeOffset<Dim>(dx, support, [&](const Vector<Dim>& r) { n += kernel.W(r.norm()); });
    return n;
}
// sum over the neighbours of an undisturbed lattice at spacing dx of V radial(r), r = |x_j - x_i|.
template<int Dim, class Radial>
double latticeRadialSum(double dx, double support, Radial&& radial)
{
    const double V = std::pow(dx, Dim);
    double sum = 0;
    forEachLatticeOffset<Dim>(dx, support, [&](const Vector<Dim>& r) {
        const double rn = r.norm();
        if (rn > 0 && rn < support) sum += V * radial(rn);
    });
    return sum;
}
// The diagonal of the Laplacian's row on an undisturbed lattice, sum 2 V |dW/dr| r / (r^2 + eta^2)
// times the normalisation `scale`: the weight of a full support.
template<int Dim, class Kernel>
double latticeDiagonal(const Kernel& kernel, double dx, double support, double eta2, double scale)
{
    return latticeRadialSum<Dim>(dx, support, [&](double r) { return -scale * 2 * kernel.dWdr(r) * r / (r * r + eta2); });
}
// Morris' Laplacian sum 2V (f_i - f_j) r.gradW/(r^2 + eta^2) applied to |x|^2 on an undisturbed
// lattice, divided into the exact 2 Dim: the factor that makes the operator exact there (at
// h = 1.3 dx it is about 4% too weak otherwise; measured as a 4.5% fast Poiseuille flow).
template<int Dim, class Kernel>
double laplacianNormalisation(const Kernel& kernel, double dx, double support, double eta2)
{
    return 2.0 * Dim / latticeRadialSum<Dim>(dx, support, [&](double r) { return -2 * kernel.dWdr(r) * r * r * r / (r * r + eta2); });
}
// The SPH gradient sum V (f_j - f_i) gradW, of the divergence and of the conservative gradient,
// applied to x on an undisturbed lattice (the trace of -sum V r (x) gradW over Dim), divided into
// the exact 1: the factor that makes both exact there, as laplacianNormalisation does for the
// Laplacian. At h = 1.3 dx with the Wendland C2 kernel the sum is 2.6% weak, so the projection
// saw 2.6% less divergence and pushed back with a 2.6% weaker gradient: measured in the still
// tank as a pressure up to 1.49% of rho g H off its depth's (0.89% with the factor), and in a
// porous bed as a gradient 3.4% above rho g (0.7%).
template<int Dim, class Kernel>
double gradientNormalisation(const Kernel& kernel, double dx, double support)
{
    return Dim / latticeRadialSum<Dim>(dx, support, [&](double r) { return -kernel.dWdr(r) * r; });
}
}  // namespace

template<int Dim>
IsphSolver<Dim>::IsphSolver(ParticleSet<Dim>& fluid, const ParticleSet<Dim>* walls, const IsphSettings<Dim>& settings,
                            std::unique_ptr<PressureSolver> pressureSolver, PhaseTimers& timers)
    : fluid_(fluid), walls_(nullptr, settings.wall, 0.0), settings_(settings), pressureSolver_(std::move(pressureSolver)), timers_(timers),
      tNeighbours_(timers.phase("neighbour search")), tPredictor_(timers.phase("predictor")),
      tAssembly_(timers.phase("pressure assembly")), tSolve_(timers.phase("pressure solve")),
      tCorrector_(timers.phase("corrector"))
{
    if (fluid.size() == 0) throw FatalError("water set '" + fluid.name() + "' is empty");
    for (const char* f : {"U", "p", "mass"})
        if (!fluid.hasField(f)) throw FatalError("water set '" + fluid.name() + "' has no field '" + f + "' (made by createParticles?)");
    fluid.template addField<scalar>("rho", settings.rho0);
    fluid.template addField<scalar>("freeSurface");
    fluid.template addField<scalar>("pressureNoise");
    // The lattice volume V0 and spacing (they set h), recorded with the set so that its restarts
    // keep them.
    volume0_ = latticeVolume(fluid, settings.rho0);
    dx_ = latticeSpacing(fluid, settings.rho0);
    fluid.setSpacing(dx_);
    walls_ = WallBoundary<Dim>(walls, settings.wall, dx_);  // checks the wall set's fields
    h_ = settings.kernel.smoothingLengthRatio * dx_;
    support_ = supportRatio(settings.kernel.kernel) * h_;
    refuseCoincidentWater();
    // The Courant number logged before the first step (a restarted run's water already moves),
    // and the stable step the start is checked against.
    for (const Vector<Dim>& v : fluid.template field<Vector<Dim>>("U")) maxSpeed_ = std::max(maxSpeed_, v.norm());
    updateWaveSpeed(fluid.position());
    n0_ = withKernel<Dim>(settings.kernel.kernel, h_, [&](const auto& k) { return latticeNumberDensity<Dim>(k, dx_, support_); });
    eta2_ = isph::laplacianEta2 * h_ * h_;
    laplacianScale_ = withKernel<Dim>(settings.kernel.kernel, h_, [&](const auto& k) {
        return laplacianNormalisation<Dim>(k, dx_, support_, eta2_);
    });
    latticeDiagonal_ = withKernel<Dim>(settings.kernel.kernel, h_, [&](const auto& k) {
        return latticeDiagonal<Dim>(k, dx_, support_, eta2_, laplacianScale_);
    });
    hardSurface_ = settings.pressureGradient == PressureGradient::corrected;
    if (!hardSurface_)
        gradientScale_ = withKernel<Dim>(settings.kernel.kernel, h_, [&](const auto& k) { return gradientNormalisation<Dim>(k, dx_, support_); });
    shiftW0_ = withKernel<Dim>(settings.kernel.kernel, h_, [&](const auto& k) { return k.W(dx_); });
}

template<int Dim>
void IsphSolver<Dim>::refuseCoincidentWater()
{
    // Two water particles at one point (overlapping fluid regions, a set written twice) have no
    // direction between them: the pressure cannot part them, and their doubled mass would stay
    // where it is for the whole run. Closer than a millionth of a spacing counts as one point.
    const auto& x = fluid_.position();
    all_ = x;
    cells_.build(all_, 0.5 * dx_, searchDomain());
    buildPairList(x, all_, cells_, isph::coincidentDistance * dx_, true, pairs_);
    for (std::size_t i = 0; i < x.size(); ++i)
        if (pairs_.begin(i) < pairs_.end(i))
        {
            const std::size_t j = pairs_.neighbours[pairs_.begin(i)];
            std::ostringstream os;
            os << "water set '" << fluid_.name() << "': particles id " << fluid_.id()[i] << " and " << fluid_.id()[j]
               << " are at the same point (" << x[i].transpose() << "), and " << pairs_.nPairs() / 2
               << " pair(s) in all: the input holds the same water twice (overlapping fluid regions in "
                  "createParticlesDict?)";
            throw FatalError(os.str());
        }
}

template<int Dim>
void IsphSolver<Dim>::buildSearchCells()
{
    const auto& x = fluid_.position();
    const std::size_t nf = x.size(), nw = walls_.size();
    all_.resize(nf + nw);
    std::copy(x.begin(), x.end(), all_.begin());
    if (walls_.set()) std::copy(walls_.set()->position().begin(), walls_.set()->position().end(), all_.begin() + long(nf));
    cells_.build(all_, isph::searchSkin * support_, searchDomain());
}

template<int Dim>
void IsphSolver<Dim>::sortByCell()
{
    if (fluid_.size() < 2) return;
    buildSearchCells();
    const std::size_t nf = fluid_.size();
    const std::vector<unsigned>& byCell = cells_.particles();
    std::vector<std::size_t>& order = sortOrder_;
    order.clear();
    for (const unsigned k : byCell)
        if (k < nf) order.push_back(k);  // the water's entries (the walls are listed among them)
    fluid_.reorder(order);
    sortedSinceStep_ = true;
}

template<int Dim>
Domain<Dim> IsphSolver<Dim>::searchDomain() const
{
    if (settings_.periodicDomain) return *settings_.periodicDomain;
    Domain<Dim> d;
    d.lower = d.upper = all_.front();
    for (const auto& x : all_)
    {
        d.lower = d.lower.cwiseMin(x);
        d.upper = d.upper.cwiseMax(x);
    }
    d.lower.array() -= support_;
    d.upper.array() += support_;
    return d;
}

template<int Dim>
double IsphSolver<Dim>::mechanicalEnergy(double datum) const
{
    const auto& m = fluid_.template field<scalar>("mass");
    const auto& u = fluid_.template field<Vector<Dim>>("U");
    const double g = settings_.gravity.norm();
    const Vector<Dim> up = g > 0 ? Vector<Dim>(-settings_.gravity / g) : Vector<Dim>::Zero();
    // Serial, so that the sum has the same bits on any number of threads (the thread count
    // changes during a run); one pass over the water is a small part of a step.
    double energy = 0;
    for (std::size_t i = 0; i < fluid_.size(); ++i) energy += m[i] * (0.5 * u[i].squaredNorm() + g * (up.dot(fluid_.position()[i]) - datum));
    return energy;
}

template<int Dim>
double IsphSolver<Dim>::lowestHeight() const
{
    const double g = settings_.gravity.norm();
    if (g == 0) return 0;
    const Vector<Dim> up = -settings_.gravity / g;
    double lowest = std::numeric_limits<double>::max();
    for (const Vector<Dim>& x : fluid_.position()) lowest = std::min(lowest, up.dot(x));
    if (walls_.set())
        for (const Vector<Dim>& x : walls_.set()->position()) lowest = std::min(lowest, up.dot(x));
    return lowest;
}

template<int Dim>
std::string IsphSolver<Dim>::fastestParticle() const
{
    const auto& u = fluid_.template field<Vector<Dim>>("U");
    if (u.empty()) return "no water";
    std::size_t fastest = 0;
    for (std::size_t i = 1; i < u.size(); ++i)
        if (u[i].squaredNorm() > u[fastest].squaredNorm()) fastest = i;
    std::ostringstream os;
    os << "fastest: particle id " << fluid_.id()[fastest] << " at (";
    for (int d = 0; d < Dim; ++d) os << (d ? " " : "") << fluid_.position()[fastest][d];
    os << "), |U| = " << u[fastest].norm() << " m/s";
    return os.str();
}

template<int Dim>
void IsphSolver<Dim>::step(double dt)
{
    // The stages time nothing themselves: the cost report's phases are these groups.
    beginStep(dt);
    timers_.time(tNeighbours_, [&] { searchNeighbours(); });
    timers_.time(tPredictor_, [&] { predict(dt); });
    timers_.time(tAssembly_, [&] {
        detectFreeSurface();
        assemblePressure(dt);
    });
    timers_.time(tSolve_, [&] { solvePressure(dt); });
    timers_.time(tCorrector_, [&] {
        correct(dt);
        shift(dt);
        finishStep(dt);
    });
}

template<int Dim>
void IsphSolver<Dim>::beginStep(double dt)
{
    lastDt_ = dt;
    sortedSinceStep_ = false;
    const std::size_t nf = fluid_.size();
    if (imposed_ && (imposed_->imposed.size() != nf || imposed_->velocity.size() != nf || imposed_->pressure.size() != nf))
        throw FatalError("the imposed water (an inlet's buffer) is not sized like water set '" + fluid_.name() + "'");
    f_ = {&fluid_.position(), &fluid_.template field<Vector<Dim>>("U"), &fluid_.template field<scalar>("p"),
          &fluid_.template field<scalar>("rho"), &fluid_.template field<scalar>("freeSurface"), &fluid_.template field<scalar>("mass"),
          &fluid_.template field<scalar>("pressureNoise")};
    for (WaterTerm<Dim>* term : terms_) term->update(fluid_);
    collectTerms();
    setVolumes();
}

template<int Dim>
void IsphSolver<Dim>::collectTerms()
{
    in_ = TermInput();
    const std::size_t nf = fluid_.size();
    std::size_t accelerations = 0;
    for (const WaterTerm<Dim>* term : terms_)
    {
        if (const PorousCoefficients<Dim>* c = term->porousMedium())
        {
            if (in_.porous) throw FatalError("two terms of the water define its porous medium; one of them is '" + term->name() + "'");
            if (!c->porosity || c->porosity->size() != nf)
                throw FatalError("term '" + term->name() + "' gives no porosity sized like water set '" + fluid_.name() + "'");
            in_.porous = c;
        }
        const auto* a = term->acceleration();
        const auto* r = term->porosityRate();
        if ((a && a->size() != nf) || (r && r->size() != nf))
            throw FatalError("term '" + term->name() + "' gives an acceleration or porosity rate not sized like water set '" + fluid_.name() + "'");
        if (a) in_.acceleration = a, ++accelerations;
        if (r)
        {
            if (in_.porosityRate) throw FatalError("two terms of the water give a porosity rate; one of them is '" + term->name() + "'");
            in_.porosityRate = r;
        }
    }
    if (accelerations < 2) return;
    // Several accelerations: their sum (one alone is read where it is, bit for bit).
    termAcceleration_.assign(nf, Vector<Dim>::Zero());
    for (const WaterTerm<Dim>* term : terms_)
        if (const auto* a = term->acceleration())
            for (std::size_t i = 0; i < nf; ++i) termAcceleration_[i] += (*a)[i];
    in_.acceleration = &termAcceleration_;
}

template<int Dim>
void IsphSolver<Dim>::setVolumes()
{
    // Each particle carries a constant mass of water; in a porous zone that water fills only eps
    // of the volume it stands for, V_i = m_i / (eps_i rho0), so the particles spread out there
    // (they move with the pore velocity and carry the apparent density eps rho0). Clear water:
    // every V_i is V0, bit for bit.
    const std::size_t nf = fluid_.size();
    volume_.assign(nf, volume0_);
    maxViscosityFactor_ = 1;
    if (!porous()) return;
    kappa_.resize(nf);
    const auto& mass = *f_.mass;
    for (std::size_t i = 0; i < nf; ++i) volume_[i] = particleVolume(mass[i], porosity(i), settings_.rho0);
    maxViscosityFactor_ = in_.porous->maxViscosityRatio;
}

template<int Dim>
void IsphSolver<Dim>::searchNeighbours()
{
    buildSearchCells();
    buildPairList(*f_.x, all_, cells_, isph::searchSkin * support_, true, pairs_);
}

template<int Dim>
void IsphSolver<Dim>::stopNonFinite(const std::vector<std::size_t>& bad, const std::string& what, double dt,
                                    const std::vector<Vector<Dim>>& positions) const
{
    std::ostringstream os;
    os << bad.size() << " water particle(s) of set '" << fluid_.name() << "' have a non-finite " << what << " the step of " << dt << " s";
    if (!bad.empty()) os << ", the first id " << fluid_.id()[bad.front()] << " at (" << positions[bad.front()].transpose() << ")";
    throw NonFiniteState(os.str(), fluid_.name(), bad);
}

const char* stepLimitName(StepLimit limit)
{
    switch (limit)
    {
    case StepLimit::flowCourant: return "maxCo";
    case StepLimit::waveCourant: return "maxWaveCo (flow plus surface-wave speed)";
    case StepLimit::viscous: return "viscosity";
    case StepLimit::acceleration: return "acceleration";
    case StepLimit::none: break;
    }
    return "none";
}

template<int Dim>
double IsphSolver<Dim>::stableDeltaT(double maxCo, StepLimit* limit) const
{
    double dt = std::numeric_limits<double>::max();
    StepLimit by = StepLimit::none;
    const auto bound = [&](double candidate, StepLimit reason) {
        if (candidate < dt) dt = candidate, by = reason;
    };
    if (maxSpeed_ > 0) bound(maxCo * h_ / maxSpeed_, StepLimit::flowCourant);
    // The free surface moves explicitly, so its fastest gravity waves, sqrt(g depth), bound the
    // step too, at maxCo or below (IsphSettings::maxWaveCourant says when below).
    if (waveSpeed_ > 0) bound(std::min(maxCo, settings_.maxWaveCourant) * h_ / (maxSpeed_ + waveSpeed_), StepLimit::waveCourant);
    if (settings_.nu > 0) bound(isph::viscousStepFactor * h_ * h_ / (settings_.nu * maxViscosityFactor_), StepLimit::viscous);
    const double a = std::max(maxAcceleration_, settings_.gravity.stableNorm());  // finite for |g| up to 1e308
    if (a > 0) bound(isph::accelerationStepFactor * std::sqrt(h_ / a), StepLimit::acceleration);
    if (limit) *limit = by;
    return dt;
}

#define SPHDEM_ISPH_MEMBERS(Dim) \
    template IsphSolver<Dim>::IsphSolver(ParticleSet<Dim>&, const ParticleSet<Dim>*, const IsphSettings<Dim>&, \
                                         std::unique_ptr<PressureSolver>, PhaseTimers&); \
    template void IsphSolver<Dim>::step(double); \
    template void IsphSolver<Dim>::beginStep(double); \
    template void IsphSolver<Dim>::searchNeighbours(); \
    template void IsphSolver<Dim>::sortByCell(); \
    template double IsphSolver<Dim>::stableDeltaT(double, StepLimit*) const; \
    template double IsphSolver<Dim>::mechanicalEnergy(double) const; \
    template double IsphSolver<Dim>::lowestHeight() const; \
    template std::string IsphSolver<Dim>::fastestParticle() const; \
    template void IsphSolver<Dim>::stopNonFinite(const std::vector<std::size_t>&, const std::string&, double, \
                                                 const std::vector<Vector<Dim>>&) const;
SPHDEM_FOR_BOTH_DIMENSIONS(SPHDEM_ISPH_MEMBERS)

}  // namespace sphdem
