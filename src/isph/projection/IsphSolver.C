#include "IsphSolver.H"
#include "error/FatalError.H"
#include "error/NonFiniteState.H"
#include "kernels/LatticeSums.H"

#include <Eigen/LU>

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
// Morris' Laplacian sum 2V (f_i - f_j) r.gradW/(r^2 + eta^2) applied to |x|^2 on an undisturbed
// lattice, divided into the exact 2 Dim: the factor that makes the operator exact there (at
// h = 1.3 dx it is about 4% too weak otherwise; measured as a 4.5% fast Poiseuille flow).
template<int Dim, class Kernel>
double laplacianNormalisation(const Kernel& kernel, double dx, double support, double eta2)
{
    const double V = std::pow(dx, Dim);
    double sum = 0;
    forEachLatticeOffset<Dim>(dx, support, [&](const Vector<Dim>& r) {
        const double rn = r.norm();
        if (rn > 0 && rn < support) sum -= 2 * V * kernel.dWdr(rn) * rn * rn * rn / (rn * rn + eta2);
    });
    return 2.0 * Dim / sum;
}
// A pressure row's (column, value) entries into column order. The water sorted by cell lists its
// neighbours in ascending index, so a row comes sorted but for its diagonal, appended last:
// that is moved into place. Other rows (across a periodic seam, water not sorted) are sorted.
void sortByColumn(std::vector<std::pair<int, double>>& row)
{
    const auto byColumn = [](const auto& a, const auto& b) { return a.first < b.first; };
    const auto last = row.end() - 1;
    if (std::is_sorted(row.begin(), last, byColumn))
        std::rotate(std::upper_bound(row.begin(), last, *last, byColumn), last, row.end());
    else
        std::sort(row.begin(), row.end(), byColumn);
}
}  // namespace

template<int Dim>
IsphSolver<Dim>::IsphSolver(ParticleSet<Dim>& fluid, const ParticleSet<Dim>* walls, const IsphSettings<Dim>& settings,
                            std::unique_ptr<PressureSolver> pressureSolver, PhaseTimers& timers)
    : fluid_(fluid), walls_(walls), settings_(settings), pressureSolver_(std::move(pressureSolver)), timers_(timers),
      tNeighbours_(timers.phase("neighbour search")), tPredictor_(timers.phase("predictor")),
      tAssembly_(timers.phase("pressure assembly")), tSolve_(timers.phase("pressure solve")),
      tCorrector_(timers.phase("corrector"))
{
    if (fluid.size() == 0) throw FatalError("water set '" + fluid.name() + "' is empty");
    for (const char* f : {"U", "p", "mass"})
        if (!fluid.hasField(f)) throw FatalError("water set '" + fluid.name() + "' has no field '" + f + "' (made by createParticles?)");
    if (walls)
    {
        for (const char* f : {"wallNormal", "wallDistance"})
            if (!walls->hasField(f)) throw FatalError("wall set '" + walls->name() + "' has no field '" + f + "'");
        wallNormal_ = &walls->template field<Vector<Dim>>("wallNormal");
        wallDistance_ = &walls->template field<scalar>("wallDistance");
    }
    fluid.template addField<scalar>("rho", settings.rho0);
    fluid.template addField<scalar>("freeSurface");
    // The lattice volume V0 (it sets dx and h): the set's spacing if it knows it (createParticles
    // records it); otherwise each particle stands for V = m / (eps rho0), V0 where it was made
    // (setPorosity gives the water made inside a porous zone the mass eps rho0 V0), and V0 is the
    // median, recorded with the set so that its restarts keep it.
    if (fluid.spacing() > 0) volume0_ = std::pow(fluid.spacing(), Dim);
    else
    {
        const auto& mass = fluid.template field<scalar>("mass");
        const std::vector<scalar>* eps = fluid.hasField("porosity") ? &fluid.template field<scalar>("porosity") : nullptr;
        std::vector<double> volumes(fluid.size());
        for (std::size_t i = 0; i < fluid.size(); ++i) volumes[i] = mass[i] / (settings.rho0 * (eps ? (*eps)[i] : 1.0));
        std::nth_element(volumes.begin(), volumes.begin() + long(volumes.size() / 2), volumes.end());
        volume0_ = volumes[volumes.size() / 2];
    }
    dx_ = fluid.spacing() > 0 ? fluid.spacing() : std::pow(volume0_, 1.0 / Dim);
    fluid.setSpacing(dx_);
    h_ = settings.kernel.smoothingLengthRatio * dx_;
    support_ = supportRatio(settings.kernel.kernel) * h_;
    refuseCoincidentWater();
    // The Courant number logged before the first step: a restarted run's water already moves.
    for (const Vector<Dim>& v : fluid.template field<Vector<Dim>>("U")) maxSpeed_ = std::max(maxSpeed_, v.norm());
    n0_ = withKernel<Dim>(settings.kernel.kernel, h_, [&](const auto& k) { return latticeNumberDensity<Dim>(k, dx_, support_); });
    laplacianScale_ = withKernel<Dim>(settings.kernel.kernel, h_, [&](const auto& k) {
        return laplacianNormalisation<Dim>(k, dx_, support_, 0.01 * h_ * h_);
    });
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
    buildPairList(x, all_, cells_, 1e-6 * dx_, true, pairs_);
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
    const std::size_t nf = x.size(), nw = walls_ ? walls_->size() : 0;
    all_.resize(nf + nw);
    std::copy(x.begin(), x.end(), all_.begin());
    if (walls_) std::copy(walls_->position().begin(), walls_->position().end(), all_.begin() + long(nf));
    cells_.build(all_, 1.1 * support_, searchDomain());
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
    double energy = 0;
#pragma omp parallel for schedule(static) reduction(+ : energy)
    for (long li = 0; li < long(fluid_.size()); ++li)
    {
        const std::size_t i = std::size_t(li);
        energy += m[i] * (0.5 * u[i].squaredNorm() + g * (up.dot(fluid_.position()[i]) - datum));
    }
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
    if (walls_)
        for (const Vector<Dim>& x : walls_->position()) lowest = std::min(lowest, up.dot(x));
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
    withKernel<Dim>(settings_.kernel.kernel, h_, [&](const auto& kernel) { stepWith(kernel, dt); });
}

template<int Dim>
template<class Kernel>
void IsphSolver<Dim>::stepWith(const Kernel& kernel, double dt)
{
    lastDt_ = dt;
    sortedSinceStep_ = false;
    const std::size_t nf = fluid_.size();
    if (imposed_ && (imposed_->imposed.size() != nf || imposed_->velocity.size() != nf || imposed_->pressure.size() != nf))
        throw FatalError("the imposed water (an inlet's buffer) is not sized like water set '" + fluid_.name() + "'");
    auto& x = fluid_.position();
    auto& u = fluid_.template field<Vector<Dim>>("U");
    auto& p = fluid_.template field<scalar>("p");
    const double rho0 = settings_.rho0, nu = settings_.nu;
    const Vector<Dim> g = settings_.gravity;
    // What drives the water besides the pressure it solves for: gravity and a periodic flow's
    // mean pressure gradient.
    const Vector<Dim> body = g - settings_.meanPressureGradient / rho0;
    const double eta2 = 0.01 * h_ * h_;
    const double R = support_;
    static const std::vector<Vector<Dim>> none;
    const auto& wallNormal = walls_ ? *wallNormal_ : none;
    const double V = volume0_;
    const bool conservative = settings_.pressureGradient == PressureGradient::conservative;

    // ---- neighbours: one list per step, 10% skin for the move to x*
    {
        PhaseTimers::Scope s(timers_, tNeighbours_);
        buildSearchCells();
        buildPairList(x, all_, cells_, 1.1 * R, true, pairs_);
    }
    const Domain<Dim>& domain = cells_.domain();
    const auto disp = [&](const Vector<Dim>& a, const Vector<Dim>& b) { return domain.displacement(a, b); };

    // Porous zones (fields set by the porous medium or the grains): eps, c_r, nu_E/nu and the
    // resistance a + b |u_r| act on the superficial velocity the particles move with. Without
    // them every factor is exactly 1 (or 0) and the step is the clear-water one, bit for bit.
    const bool porous = fluid_.hasField("porosity");
    static const std::vector<scalar> noScalar;
    static const std::vector<Vector<Dim>> noVector;
    const auto& eps = porous ? fluid_.template field<scalar>("porosity") : noScalar;
    // Optional porous fields: a fixed medium has them all; porosity from moving grains only eps
    // (c_r = 1, nu_E = nu, no resistance: the grains' drag comes back as the coupling acceleration).
    const auto optional = [&](const char* name) { return porous && fluid_.hasField(name) ? &fluid_.template field<scalar>(name) : nullptr; };
    const std::vector<scalar>* cr = optional("addedMass");
    const std::vector<scalar>* nuFactor = optional("viscosityFactor");
    const std::vector<scalar>* resA = optional("resistanceLinear");
    const std::vector<scalar>* resB = resA ? optional("resistanceQuadratic") : nullptr;
    if (resA && !resB) throw FatalError("water set '" + fluid_.name() + "' has resistanceLinear but no resistanceQuadratic");
    const auto& grainU = resA ? fluid_.template field<Vector<Dim>>("grainVelocity") : noVector;
    // Each particle carries a constant mass of water; in a porous zone that water fills only eps
    // of the volume it stands for, V_i = m_i / (eps_i rho0), so the particles spread out there
    // (DESIGN.md: they move with the pore velocity and carry the apparent density eps rho0).
    // Clear water: every V_i is V, bit for bit.
    volume_.assign(nf, V);
    if (porous)
    {
        kappa_.resize(nf);
        const auto& mass = fluid_.template field<scalar>("mass");
        for (std::size_t i = 0; i < nf; ++i) volume_[i] = mass[i] / (rho0 * eps[i]);
    }
    const auto volumeOf = [&](unsigned j) { return j < nf ? volume_[j] : V; };

    // ---- 1. predictor
    {
        PhaseTimers::Scope s(timers_, tPredictor_);
        uStar_.resize(nf);
        xOld_ = x;
        double fastestDecay = 0;
#pragma omp parallel for schedule(static) reduction(max : fastestDecay)
        for (long li = 0; li < long(nf); ++li)
        {
            const std::size_t i = std::size_t(li);
            if (isImposed(i))
            {
                uStar_[i] = imposed_->velocity[i];
                if (porous) kappa_[i] = 1;
                continue;
            }
            const double bodyFactor = cr ? 1.0 / (*cr)[i] : 1.0, viscousFactor = (nuFactor ? (*nuFactor)[i] : 1.0) * bodyFactor;
            Vector<Dim> a = bodyFactor * (couplingAcceleration_ ? Vector<Dim>(body + (*couplingAcceleration_)[i]) : body);
            for (std::size_t q = pairs_.begin(i); q < pairs_.end(i); ++q)
            {
                const unsigned j = pairs_.neighbours[q];
                const Vector<Dim> r = disp(x[i], all_[j]);
                const double rn = r.norm();
                if (rn >= R || rn == 0) continue;
                const double F = laplacianScale_ * kernel.dWdr(rn) * rn / (rn * rn + eta2);
                const Vector<Dim> du = j < nf ? Vector<Dim>(u[i] - u[j]) : wallVelocityJump(u[i], r, j - nf);
                a += viscousFactor * (2 * nu * volumeOf(j) * F * du);
            }
            if (!porous)
            {
                uStar_[i] = u[i] + dt * a;
                continue;
            }
            // Resistance (a + b |u_r|) u_r per unit water mass, u_r = eps (u - v_s) the superficial
            // slip, point-implicit with |u_r| from the last step: u* = (u + dt (a + (eps K/c_r) v_s)) / D,
            // D = 1 + dt eps K / c_r. The pressure gradient enters with the same 1/(c_r D) (kappa
            // below), so a steady flow balances K eps u = g - grad p / rho exactly (Darcy-Forchheimer
            // in the superficial velocity), and dt K may exceed 1 (sand at the flow's CFL step).
            const double K = resA ? (*resA)[i] + (*resB)[i] * eps[i] * (u[i] - grainU[i]).norm() : 0.0;
            const double decay = bodyFactor * eps[i] * K, D = 1 + dt * decay;
            uStar_[i] = (u[i] + dt * a + (resA ? Vector<Dim>(dt * decay * grainU[i]) : Vector<Dim>::Zero())) / D;
            kappa_[i] = bodyFactor / D;
            fastestDecay = std::max(fastestDecay, decay);
        }
        resistanceRate_ = fastestDecay;
        for (std::size_t i = 0; i < nf; ++i)
        {
            all_[i] = x[i] + dt * uStar_[i];
            if (settings_.periodicDomain) settings_.periodicDomain->wrap(all_[i]);
        }
    }

    // ---- 2.-3. free surface and the pressure equation at x*
    {
        PhaseTimers::Scope s(timers_, tAssembly_);
        auto& surface = fluid_.template field<scalar>("freeSurface");
        // The apparent density over its target eps_i rho0, summed while the support pairs at x* are
        // cached for the sweeps that follow. Porous zones: water neighbours weighted by the water
        // volume they carry relative to a lattice cell of i's medium, walls as if filled with that
        // medium (weights exactly 1 in clear water).
        densityRatio_.resize(nf);
#pragma omp parallel for schedule(static)
        for (long li = 0; li < long(nf); ++li)
            densityRatio_[std::size_t(li)] = (porous ? volume_[std::size_t(li)] / V : 1.0) * kernel.W(0);
        buildSupportPairs(pairs_, all_, domain, kernel, R, supportPairs_, [&](std::size_t i, unsigned j, double W) {
            const double weight = porous && j < nf ? eps[j] * volume_[j] / (eps[i] * V) : 1.0;
            densityRatio_[i] += weight * W;
        });
#pragma omp parallel for schedule(static)
        for (long li = 0; li < long(nf); ++li)
        {
            const std::size_t i = std::size_t(li);
            densityRatio_[i] /= n0_;
            surface[i] = densityRatio_[i] < settings_.freeSurfaceThreshold ? 1.0 : 0.0;
        }
        pinFloatingClusters(surface);
        // Rows for the water off the free surface (p = 0 there). Tried and not kept: a row for
        // every particle, the surface ones decoupled, so that the size stays and BoomerAMG keeps
        // its hierarchy between steps: over the 2D gate collapse to 1 s the kept hierarchies cost
        // more iterations than the setups they saved (pressure solve 545 s against 325 s).
        row_.assign(nf, -1);
        long rows = 0;
        nSurface_ = 0;
        for (std::size_t i = 0; i < nf; ++i)
            if (surface[i] > 0) ++nSurface_;
            else if (!isImposed(i)) row_[i] = rows++;
        rhs_.setZero(rows);
        pressure_.resize(rows);
        const double alpha = settings_.densityRelaxation;
        // The matrix's row offsets first: a row holds its diagonal and the water neighbours that
        // have rows, each once (the pair list visits every cell once). Then the rows in parallel,
        // each sorted by column in its thread's buffer and written straight into the CSR arrays.
        rowLength_.assign(nf, 0);
#pragma omp parallel for schedule(static)
        for (long li = 0; li < long(nf); ++li)
        {
            const std::size_t i = std::size_t(li);
            if (row_[i] < 0) continue;
            int length = 1;
            for (std::size_t q = supportPairs_.begin(i); q < supportPairs_.end(i); ++q)
            {
                const unsigned j = supportPairs_.neighbours[q];
                length += int(j < nf && row_[j] >= 0);
            }
            rowLength_[i] = length;
        }
        matrix_.resize(rows, rows);
        int* outer = matrix_.outerIndexPtr();
        outer[0] = 0;
        for (std::size_t i = 0; i < nf; ++i)
            if (row_[i] >= 0) outer[row_[i] + 1] = outer[row_[i]] + rowLength_[i];
        matrix_.resizeNonZeros(outer[rows]);
        static thread_local std::vector<std::pair<int, double>> threadRow;
#pragma omp parallel for schedule(static)
        for (long li = 0; li < long(nf); ++li)
        {
            const std::size_t i = std::size_t(li);
            const long ri = row_[i];
            if (ri < 0) continue;
            std::vector<std::pair<int, double>>& row = threadRow;  // bound once: each thread_local use is a call
            row.clear();
            double diagonal = 0, divergence = 0, wallFlux = 0, givenFlux = 0;
            for (std::size_t q = supportPairs_.begin(i); q < supportPairs_.end(i); ++q)
            {
                const unsigned j = supportPairs_.neighbours[q];
                const Vector<Dim> r = predictedDisplacement(i, j);
                const double r2 = r.squaredNorm(), gradFactor = supportPairs_.gradFactor[q];
                const Vector<Dim> gradW = gradFactor * r;
                // The pair's volume: symmetric (harmonic mean) so that the matrix is; V in clear water.
                const double Vj = volumeOf(j), Vij = Vj == volume_[i] ? Vj : 2 * Vj * volume_[i] / (Vj + volume_[i]);
                double A = laplacianScale_ * 2 * Vij * gradFactor * r2 / (r2 + eta2);  // < 0
                // Porous zones: the water's continuity is div(eps u) = -d eps/dt (a particle entering
                // a lower porosity expands its water), so the projection is div(eps kappa grad p) =
                // rho0 (div(eps u*) + d eps/dt)/dt; the harmonic mean of the pair's eps kappa keeps the matrix
                // symmetric, and every factor is exactly 1 in clear water.
                if (porous && j < nf)
                {
                    const double wi = eps[i] * kappa_[i], wj = eps[j] * kappa_[j];
                    A *= 2 * wi * wj / (wi + wj);
                }
                if (j < nf)
                {
                    divergence += porous ? volume_[j] * (eps[j] * uStar_[j] - eps[i] * uStar_[i]).dot(gradW)
                                         : volume_[j] * (uStar_[j] - uStar_[i]).dot(gradW);
                    diagonal -= A;
                    if (row_[j] >= 0) row.emplace_back(int(row_[j]), A);
                    else if (isImposed(j) && surface[j] == 0) givenFlux += A * imposed_->pressure[j];  // Dirichlet p_j
                }
                else
                {
                    // The projection's wall condition dp/dn = rho0/dt (u* - u_w).n through a ghost
                    // pressure p_w = p_i + rho0/dt (u*.n)(n.(x_w - x_i)); walls then add no
                    // velocity jump to the divergence (that would count the same flux twice).
                    // Both signs of u*.n: stopping only the water that moves in would ratchet the
                    // water away from the walls (measured: a drift off the side walls of a tank).
                    const Vector<Dim>& n = wallNormal[j - nf];
                    const double un = uStar_[i].dot(n);
                    // (porous: the ghost that makes kappa dp/dn stop u*.n, on the row's eps kappa)
                    wallFlux += (porous ? eps[i] : 1.0) * A * rho0 / dt * un * n.dot(r);
                }
            }
            if (diagonal <= 0) diagonal = 1;  // isolated from other water: keep the row regular
            row.emplace_back(int(ri), diagonal);
            sortByColumn(row);
            for (std::size_t k = 0; k < row.size(); ++k)
            {
                matrix_.innerIndexPtr()[outer[ri] + long(k)] = row[k].first;
                matrix_.valuePtr()[outer[ri] + long(k)] = row[k].second;
            }
            // Moving grains: div(eps u) = -d eps/dt (water leaves where grains gather).
            if (porosityRate_) divergence += (*porosityRate_)[i];
            const double source = divergence / dt + (porous ? eps[i] : 1.0) * alpha * (1 - densityRatio_[i]) / (dt * dt);
            rhs_[ri] = -rho0 * source + wallFlux - givenFlux;
            pressure_[ri] = p[i];
        }
    }
    {
        PhaseTimers::Scope s(timers_, tSolve_);
        lastSolve_ = pressureSolver_->solve(matrix_, rhs_, pressure_);
        // A non-finite residual comes from a non-finite state (a predicted velocity, a source):
        // name those particles rather than blame the solver.
        if (!std::isfinite(lastSolve_.finalResidual))
        {
            std::vector<std::size_t> bad;
            for (std::size_t i = 0; i < nf; ++i)
                if (!uStar_[i].allFinite() || !std::isfinite(densityRatio_[i]) || (row_[i] >= 0 && !std::isfinite(rhs_[row_[i]])))
                    bad.push_back(i);
            std::ostringstream os;
            os << bad.size() << " water particle(s) of set '" << fluid_.name()
               << "' have a non-finite predicted velocity or pressure source in the step of " << dt << " s";
            if (!bad.empty()) os << ", the first id " << fluid_.id()[bad.front()] << " at (" << x[bad.front()].transpose() << ")";
            throw NonFiniteState(os.str(), fluid_.name(), bad);
        }
        if (!lastSolve_.converged && pressureSolver_->stopOnFailure())
        {
            std::ostringstream os;
            os << "the pressure solve did not converge (" << lastSolve_.solverName << ", final residual "
               << lastSolve_.finalResidual << " after " << lastSolve_.iterations
               << " iterations); raise maxIter, or set onFailure continue in system/fvSolution solvers.p";
            throw FatalError(os.str());
        }
    }

    // ---- 4. corrector
    {
        PhaseTimers::Scope s(timers_, tCorrector_);
        // Water in these flows does not sustain tension: a negative pressure (a thin tongue of
        // water leaving a wall, a front tip beside the floor) is cut to zero, or it pulls those
        // few particles apart (measured: -7500 Pa at a dam-break tip, then blow-up).
        const auto& surface = fluid_.template field<scalar>("freeSurface");
        for (std::size_t i = 0; i < nf; ++i)
            p[i] = row_[i] >= 0 ? pressure_[row_[i]] : isImposed(i) && surface[i] == 0 ? imposed_->pressure[i] : 0.0;
        // A pinned cluster (no free surface) has a free pressure level: lift it so that its
        // lowest pressure is zero, so that the cut below does not change its gradients.
        if (!pinned_.empty())
        {
            std::vector<double> lowest(pinned_.size(), 0.0);
            for (std::size_t i = 0; i < nf; ++i)
                if (cluster_[i] >= 0 && pinned_[std::size_t(cluster_[i])]) lowest[std::size_t(cluster_[i])] = std::min(lowest[std::size_t(cluster_[i])], p[i]);
            for (std::size_t i = 0; i < nf; ++i)
                if (cluster_[i] >= 0 && pinned_[std::size_t(cluster_[i])]) p[i] -= lowest[std::size_t(cluster_[i])];
        }
        for (std::size_t i = 0; i < nf; ++i) p[i] = std::max(p[i], 0.0);
        auto& rho = fluid_.template field<scalar>("rho");
        findNearestWalls();
        double maxSpeed = 0, maxAcceleration = 0;
        long nonFinite = 0;  // counted apart: std::max drops a NaN
#pragma omp parallel for schedule(static) reduction(max : maxSpeed, maxAcceleration) reduction(+ : nonFinite)
        for (long li = 0; li < long(nf); ++li)
        {
            const std::size_t i = std::size_t(li);
            if (isImposed(i))
            {
                u[i] = imposed_->velocity[i];
                maxSpeed = std::max(maxSpeed, u[i].norm());
                rho[i] = rho0 * (porous ? eps[i] : 1.0) * densityRatio_[i];
                continue;
            }
            const Vector<Dim> gradP = conservative ? conservativeGradient(i, dt, wallNormal, porous, [](std::size_t, const Vector<Dim>&) {})
                                                   : correctedGradient(i);
            Vector<Dim> uNew = uStar_[i] - (porous ? dt * kappa_[i] : dt) / rho0 * gradP;
            // Kinematic no-penetration: within half a spacing of a wall surface, water does not
            // move further into it. The pressure condition cannot act on free-surface particles
            // (a thin front running along a floor), which otherwise cross the wall.
            if (nearestWall_[i] >= 0)
            {
                const Vector<Dim>& n = wallNormal[std::size_t(nearestWall_[i])];
                const double un = uNew.dot(n);
                if (un < 0 && wallGap_[i] < 0.5 * dx_) uNew -= un * n;
            }
            maxAcceleration = std::max(maxAcceleration, ((uNew - u[i]) / dt).norm());
            u[i] = uNew;
            maxSpeed = std::max(maxSpeed, uNew.norm());
            if (!std::isfinite(uNew.squaredNorm())) ++nonFinite;
            rho[i] = rho0 * (porous ? eps[i] : 1.0) * densityRatio_[i];  // the apparent density
        }
        shift_.assign(nf, Vector<Dim>::Zero());
        if (settings_.shiftingCoefficient > 0) computeShift(kernel, dt);
        if (imposed_)
            for (std::size_t i = 0; i < nf; ++i)
                if (isImposed(i)) shift_[i].setZero();  // a buffer moves as a lattice
        for (std::size_t i = 0; i < nf; ++i)
        {
            x[i] = xOld_[i] + dt * u[i] + shift_[i];
            if (settings_.periodicDomain) settings_.periodicDomain->wrap(x[i]);
        }
        maxSpeed_ = maxSpeed;
        maxAcceleration_ = maxAcceleration;
        // Depth of the water along gravity, for the speed of its surface waves.
        const double gn = g.norm();
        if (gn > 0)
        {
            double lo = std::numeric_limits<double>::max(), hi = -lo;
            for (std::size_t i = 0; i < nf; ++i)
            {
                const double z = -x[i].dot(g) / gn;
                lo = std::min(lo, z);
                hi = std::max(hi, z);
            }
            waveSpeed_ = std::sqrt(gn * (hi - lo + dx_));
        }
        // A non-finite state stops the run here, naming the particles (at their positions before
        // the step, which the set gets back), instead of spreading NaN.
        if (nonFinite > 0 || !std::isfinite(maxSpeed) || !std::isfinite(maxAcceleration))
        {
            std::vector<std::size_t> bad;
            for (std::size_t i = 0; i < nf; ++i)
                if (!std::isfinite(u[i].squaredNorm()) || !std::isfinite(p[i])) bad.push_back(i);  // (overflow too)
            x = xOld_;
            std::ostringstream os;
            os << bad.size() << " water particle(s) of set '" << fluid_.name() << "' have a non-finite velocity or pressure after the step of "
               << dt << " s";
            if (!bad.empty()) os << ", the first id " << fluid_.id()[bad.front()] << " at (" << xOld_[bad.front()].transpose() << ")";
            throw NonFiniteState(os.str(), fluid_.name(), bad);
        }
    }
}

template<int Dim>
Vector<Dim> IsphSolver<Dim>::correctedGradient(std::size_t i) const
{
    // B sum V (p_j - p_i) gradW over the water neighbours, with B = [sum V (x_j - x_i) (x) gradW]^-1
    // over the same neighbours: exact for linear pressure fields also where the support is cut by
    // the free surface or a wall.
    const std::size_t nf = fluid_.size();
    const auto& p = fluid_.template field<scalar>("p");
    Vector<Dim> sum = Vector<Dim>::Zero();
    Tensor<Dim> moment = Tensor<Dim>::Zero();
    for (std::size_t q = supportPairs_.begin(i); q < supportPairs_.end(i); ++q)
    {
        const unsigned j = supportPairs_.neighbours[q];
        if (j >= nf) continue;
        const Vector<Dim> r = predictedDisplacement(i, j);
        const Vector<Dim> gradW = supportPairs_.gradFactor[q] * r;
        sum += volume_[j] * (p[j] - p[i]) * gradW;
        moment -= volume_[j] * r * gradW.transpose();
    }
    Tensor<Dim> B;
    bool invertible = false;
    double determinant = 0;
    moment.computeInverseAndDetWithCheck(B, determinant, invertible);
    // A splash with few neighbours has a near-singular moment: use the plain sum there.
    return invertible && std::abs(determinant) > 0.1 ? Vector<Dim>(B * sum) : sum;
}

template<int Dim>
template<class WallTerm>
Vector<Dim> IsphSolver<Dim>::conservativeGradient(std::size_t i, double dt,
                                                  const std::vector<Vector<Dim>>& wallNormal, bool porous, WallTerm&& onWall) const
{
    // grad p_i = sum_j V (p_i + p_j) gradW_ij over water and walls: the negative adjoint of the
    // divergence sum_j V (u_j - u_i).gradW_ij of the pressure equation, so the projection can only
    // take kinetic energy out of the flow, and every pair pushes apart (p >= 0). A wall particle
    // carries the ghost pressure of the projection's wall condition, p_w = p_i + (x_w - x_i).grad_t p
    // - rho0/dt (u*.n)(n.(x_i - x_w)), with the tangential gradient grad_t p from the corrected one:
    // then still water beside a wall of any orientation stays hydrostatic. Measured (doc/isph.md):
    // with the corrected gradient alone a dam break gains energy at the far wall's impact
    // (+13 J on 3.7 J at a/20 by 0.72 s) and blows up; with this one it loses energy steadily.
    const std::size_t nf = fluid_.size();
    const auto& p = fluid_.template field<scalar>("p");
    const double rho0 = settings_.rho0;
    Vector<Dim> gradP = Vector<Dim>::Zero(), corrected;
    bool haveCorrected = false;  // needed only beside walls
    for (std::size_t q = supportPairs_.begin(i); q < supportPairs_.end(i); ++q)
    {
        const unsigned j = supportPairs_.neighbours[q];
        const Vector<Dim> r = predictedDisplacement(i, j);
        double pj, Vj = volume0_;
        if (j < nf) pj = p[j], Vj = volume_[j];
        else
        {
            if (!haveCorrected) corrected = correctedGradient(i), haveCorrected = true;
            const Vector<Dim>& n = wallNormal[j - nf];
            const Vector<Dim> tangential = corrected - corrected.dot(n) * n;
            const double k = porous ? kappa_[i] : 1.0;  // porous: kappa dp/dn stops u*.n
            pj = std::max(0.0, p[i] - r.dot(tangential) - rho0 / (k * dt) * uStar_[i].dot(n) * n.dot(r));
        }
        const Vector<Dim> term = Vj * (p[i] + pj) * supportPairs_.gradFactor[q] * r;
        gradP += term;
        if (j >= nf) onWall(j - nf, term);
    }
    return gradP;
}

template<int Dim>
Vector<Dim> IsphSolver<Dim>::wallVelocityJump(const Vector<Dim>& ui, const Vector<Dim>& r, std::size_t w) const
{
    // beta capped at 1.5: a particle nearer the surface than the wall particle is beyond it would
    // otherwise see an unbounded jump.
    const Vector<Dim>& n = (*wallNormal_)[w];
    const double wallDistance = (*wallDistance_)[w];
    const double di = std::max(r.dot(n) - wallDistance, 0.1 * dx_);
    const double beta = std::min(1.5, 1 + wallDistance / di);
    return settings_.wall == WallCondition::noSlip ? Vector<Dim>(beta * ui) : Vector<Dim>(beta * ui.dot(n) * n);
}

template<int Dim>
void IsphSolver<Dim>::wallForces(std::vector<Vector<Dim>>& pressure, std::vector<Vector<Dim>>& viscous) const
{
    const std::size_t nw = walls_ ? walls_->size() : 0;
    pressure.assign(nw, Vector<Dim>::Zero());
    viscous.assign(nw, Vector<Dim>::Zero());
    // No walls, no step taken yet, or water added, removed or reordered since the step (its pairs
    // would name other particles): no forces.
    if (nw == 0 || lastDt_ <= 0 || sortedSinceStep_ || supportPairs_.nParticles() != fluid_.size()) return;
    // Serial over the water (each scatters into its walls): this runs at a function object's
    // write times only. The pair geometry is the last step's, at the predicted positions.
    const std::size_t nf = fluid_.size();
    const auto& m = fluid_.template field<scalar>("mass");
    const auto& u = fluid_.template field<Vector<Dim>>("U");
    const auto& wallNormal = walls_->template field<Vector<Dim>>("wallNormal");
    const bool porous = fluid_.hasField("porosity");
    const auto optional = [&](const char* name) { return porous && fluid_.hasField(name) ? &fluid_.template field<scalar>(name) : nullptr; };
    const std::vector<scalar>* cr = optional("addedMass");
    const std::vector<scalar>* nuFactor = optional("viscosityFactor");
    const double rho0 = settings_.rho0, nu = settings_.nu, eta2 = 0.01 * h_ * h_;
    for (std::size_t i = 0; i < nf; ++i)
    {
        if (isImposed(i)) continue;
        // The water's acceleration from a wall term is -(kappa / rho0) term: the wall gets the opposite force.
        const double k = porous ? kappa_[i] : 1.0;
        conservativeGradient(i, lastDt_, wallNormal, porous,
                             [&](std::size_t w, const Vector<Dim>& term) { pressure[w] += m[i] * k / rho0 * term; });
        const double viscousFactor = (nuFactor ? (*nuFactor)[i] : 1.0) / (cr ? (*cr)[i] : 1.0);
        for (std::size_t q = supportPairs_.begin(i); q < supportPairs_.end(i); ++q)
        {
            const unsigned j = supportPairs_.neighbours[q];
            if (j < nf) continue;
            const Vector<Dim> r = predictedDisplacement(i, j);
            const double r2 = r.squaredNorm();
            const double F = laplacianScale_ * supportPairs_.gradFactor[q] * r2 / (r2 + eta2);
            viscous[j - nf] -= m[i] * viscousFactor * 2 * nu * volume0_ * F * wallVelocityJump(u[i], r, j - nf);
        }
    }
}

template<int Dim>
void IsphSolver<Dim>::findNearestWalls()
{
    // Distance of each water particle at its predicted position to the nearest wall surface
    // (through the closest wall particle within the kernel support: its normal and distance to
    // the true surface), from all_.
    const std::size_t nf = fluid_.size();
    nearestWall_.assign(nf, -1);
    wallGap_.assign(nf, std::numeric_limits<double>::max());
    if (!walls_) return;
    const auto& wallNormal = walls_->template field<Vector<Dim>>("wallNormal");
    const auto& wallDistance = walls_->template field<scalar>("wallDistance");
#pragma omp parallel for schedule(static)
    for (long li = 0; li < long(nf); ++li)
    {
        const std::size_t i = std::size_t(li);
        double closest = std::numeric_limits<double>::max();
        for (std::size_t q = supportPairs_.begin(i); q < supportPairs_.end(i); ++q)
        {
            const unsigned j = supportPairs_.neighbours[q];
            if (j < nf) continue;
            const Vector<Dim> r = predictedDisplacement(i, j);
            if (r.squaredNorm() < closest)
            {
                closest = r.squaredNorm();
                nearestWall_[i] = long(j - nf);
                wallGap_[i] = r.dot(wallNormal[j - nf]) - wallDistance[j - nf];
            }
        }
    }
}

template<int Dim>
void IsphSolver<Dim>::pinFloatingClusters(std::vector<scalar>& surface)
{
    // Water connected (within the kernel support) to no free-surface particle has its pressure
    // defined only up to a constant: a closed or periodic box, or a lump of water resting against
    // a wall whose particles all count as interior. The pressure matrix would be singular there,
    // so the lowest-density particle of each such cluster gets p = 0.
    // The clusters are the components of the interior water's pairs, united on all threads; each
    // is numbered by its smallest member, in ascending order, whatever the thread count.
    const std::size_t nf = fluid_.size();
    const auto interior = [&](std::size_t i) { return surface[i] == 0 && !isImposed(i); };
    clusters_.reset(nf);
    touchesSurface_.assign(nf, 0);
#pragma omp parallel for schedule(static)
    for (long li = 0; li < long(nf); ++li)
    {
        const std::size_t i = std::size_t(li);
        if (!interior(i)) continue;
        for (std::size_t q = supportPairs_.begin(i); q < supportPairs_.end(i); ++q)
        {
            const unsigned j = supportPairs_.neighbours[q];
            if (j >= nf || supportPairs_.gradFactor[q] == 0) continue;
            if (!interior(j)) touchesSurface_[i] = 1;  // both hold a given pressure
            else if (j > i) clusters_.unite(unsigned(i), j);
        }
    }
    cluster_.assign(nf, -1);
    pinned_.clear();
    lowestInCluster_.clear();
    for (std::size_t i = 0; i < nf; ++i)
    {
        if (!interior(i)) continue;
        const unsigned root = clusters_.find(unsigned(i));
        if (root == i)
        {
            cluster_[i] = int(pinned_.size());
            pinned_.push_back(1);
            lowestInCluster_.push_back(i);
        }
        const std::size_t c = std::size_t(cluster_[root]);  // root <= i: numbered already
        cluster_[i] = int(c);
        if (touchesSurface_[i]) pinned_[c] = 0;
        if (densityRatio_[i] < densityRatio_[lowestInCluster_[c]]) lowestInCluster_[c] = i;
    }
    for (std::size_t c = 0; c < pinned_.size(); ++c)
        if (pinned_[c]) surface[lowestInCluster_[c]] = 1;
}

template<int Dim>
template<class Kernel>
void IsphSolver<Dim>::computeShift(const Kernel& kernel, double dt)
{
    // Skillen et al. (2013): dr_i = -A h |u_i| dt grad C_i, grad C_i = sum_j V (1 + 0.2 (W/W(dx))^4) gradW
    // over water and walls (walls keep the water from being shifted into them). Where the
    // support is cut by the free surface only the tangential part is kept, so the surface does
    // not diffuse outwards; a shift is at most 0.1 dx per step.
    const std::size_t nf = fluid_.size();
    const auto& u = fluid_.template field<Vector<Dim>>("U");
    const auto& surface = fluid_.template field<scalar>("freeSurface");
    const double V = volume0_, Wdx = kernel.W(dx_), A = settings_.shiftingCoefficient;
#pragma omp parallel for schedule(static)
    for (long li = 0; li < long(nf); ++li)
    {
        const std::size_t i = std::size_t(li);
        Vector<Dim> gradC = Vector<Dim>::Zero();
        bool nearSurface = surface[i] > 0;
        for (std::size_t q = supportPairs_.begin(i); q < supportPairs_.end(i); ++q)
        {
            const unsigned j = supportPairs_.neighbours[q];
            const Vector<Dim> r = predictedDisplacement(i, j);
            const double ratio = supportPairs_.W[q] / Wdx;
            gradC += (j < nf ? volume_[j] : V) * (1 + 0.2 * ratio * ratio * ratio * ratio) * supportPairs_.gradFactor[q] * r;
            if (j < nf && surface[j] > 0) nearSurface = true;
        }
        Vector<Dim> dr = -A * h_ * u[i].norm() * dt * gradC;
        if (nearSurface && gradC.norm() > 0)
        {
            const Vector<Dim> n = -gradC.normalized();  // out of the water
            dr -= dr.dot(n) * n;
        }
        const double limit = 0.1 * dx_;
        if (dr.norm() > limit) dr *= limit / dr.norm();
        shift_[i] = dr;
    }
}

template<int Dim>
double IsphSolver<Dim>::stableDeltaT(double maxCo) const
{
    double dt = std::numeric_limits<double>::max();
    if (maxSpeed_ > 0) dt = std::min(dt, maxCo * h_ / maxSpeed_);
    // The free surface moves explicitly, so its fastest gravity waves, sqrt(g depth), bound the
    // step too. Measured on a still tank (40 particles deep, h = 1.3 dx): Courant numbers of the
    // wave speed of 0.2 and above let a sloshing mode grow; 0.1 damps it (velocities fall to
    // 2e-5 m/s over 1 s). Hence at most 0.1 whatever maxCo says.
    if (waveSpeed_ > 0) dt = std::min(dt, std::min(maxCo, 0.1) * h_ / (maxSpeed_ + waveSpeed_));
    if (settings_.nu > 0) dt = std::min(dt, 0.125 * h_ * h_ / (settings_.nu * maxViscosityFactor_));
    const double a = std::max(maxAcceleration_, settings_.gravity.norm());
    if (a > 0) dt = std::min(dt, 0.25 * std::sqrt(h_ / a));
    return dt;
}

template class IsphSolver<2>;
template class IsphSolver<3>;

}  // namespace sphdem
