// The ISPH step's detectFreeSurface, assemblePressure and solvePressure (IsphSolver.H): the free
// surface at the predicted positions, the pressure equation mixing the divergence-free and
// density-invariance conditions,
//     lap p / rho0 = div u* / dt + alpha (1 - rho* / (eps rho0)) / dt^2,
// (porous zones: div(eps kappa grad p) / rho0 = (div(eps u*) + d eps/dt) / dt + eps alpha (...)),
// walls as its Neumann condition through ghost pressures, and its solution.

#include "IsphSolver.H"
#include "error/FatalError.H"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sphdem
{

namespace
{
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
void IsphSolver<Dim>::detectFreeSurface()
{
    withKernel<Dim>(settings_.kernel.kernel, h_, [&](const auto& kernel) { densityAtPrediction(kernel); });
    auto& surface = *f_.surface;
#pragma omp parallel for schedule(static)
    for (long li = 0; li < long(fluid_.size()); ++li)
    {
        const std::size_t i = std::size_t(li);
        densityRatio_[i] /= n0_;
        surface[i] = densityRatio_[i] < settings_.freeSurfaceThreshold ? 1.0 : 0.0;
    }
    pinFloatingClusters(surface);
}

template<int Dim>
template<class Kernel>
void IsphSolver<Dim>::densityAtPrediction(const Kernel& kernel)
{
    // The apparent density over its target eps_i rho0 (unnormalised), summed while the support
    // pairs at x* are cached for the sweeps that follow. Porous zones: water neighbours weighted
    // by the water volume they carry relative to a lattice cell of i's medium, walls as if filled
    // with that medium (weights exactly 1 in clear water).
    const std::size_t nf = fluid_.size();
    const double V = volume0_;
    const bool porousWater = porous();
    const double* eps = porousWater ? in_.porous->porosity->data() : nullptr;
    densityRatio_.resize(nf);
#pragma omp parallel for schedule(static)
    for (long li = 0; li < long(nf); ++li)
        densityRatio_[std::size_t(li)] = (porousWater ? volume_[std::size_t(li)] / V : 1.0) * kernel.W(0);
    buildSupportPairs(pairs_, all_, cells_.domain(), kernel, support_, supportPairs_, [&](std::size_t i, unsigned j, double W) {
        const double weight = porousWater && j < nf ? eps[j] * volume_[j] / (eps[i] * V) : 1.0;
        densityRatio_[i] += weight * W;
    });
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
void IsphSolver<Dim>::assemblePressure(double dt)
{
    numberPressureRows();
    sizePressureRows();
    const std::size_t nf = fluid_.size();
    static thread_local std::vector<std::pair<int, double>> threadRow;  // each thread's row buffer, kept between steps
#pragma omp parallel for schedule(static)
    for (long li = 0; li < long(nf); ++li)
        if (row_[std::size_t(li)] >= 0) fillPressureRow(std::size_t(li), dt, threadRow);
}

template<int Dim>
void IsphSolver<Dim>::numberPressureRows()
{
    // Rows for the water off the free surface (p = 0 there). Tried and not kept: a row for
    // every particle, the surface ones decoupled, so that the size stays and BoomerAMG keeps
    // its hierarchy between steps: over the 2D gate collapse to 1 s the kept hierarchies cost
    // more iterations than the setups they saved (pressure solve 545 s against 325 s).
    const std::size_t nf = fluid_.size();
    const auto& surface = *f_.surface;
    row_.assign(nf, -1);
    long rows = 0;
    nSurface_ = 0;
    for (std::size_t i = 0; i < nf; ++i)
        if (surface[i] > 0) ++nSurface_;
        else if (!isImposed(i)) row_[i] = rows++;
    rhs_.setZero(rows);
    pressure_.resize(rows);
}

template<int Dim>
void IsphSolver<Dim>::sizePressureRows()
{
    // The matrix's row offsets first: a row holds its diagonal and the water neighbours that
    // have rows, each once (the pair list visits every cell once). The rows are then filled in
    // parallel, each sorted by column in its thread's buffer and written straight into the CSR
    // arrays.
    const std::size_t nf = fluid_.size();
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
    const long rows = rhs_.size();
    matrix_.resize(rows, rows);
    int* outer = matrix_.outerIndexPtr();
    outer[0] = 0;
    for (std::size_t i = 0; i < nf; ++i)
        if (row_[i] >= 0) outer[row_[i] + 1] = outer[row_[i]] + rowLength_[i];
    matrix_.resizeNonZeros(outer[rows]);
}

template<int Dim>
void IsphSolver<Dim>::fillPressureRow(std::size_t i, double dt, std::vector<std::pair<int, double>>& row)
{
    const std::size_t nf = fluid_.size();
    const double rho0 = settings_.rho0;
    const auto& surface = *f_.surface;
    const bool porousWater = porous();
    const double* eps = porousWater ? in_.porous->porosity->data() : nullptr;  // read once, not per pair
    const long ri = row_[i];
    row.clear();
    double diagonal = 0, divergence = 0, wallFlux = 0, givenFlux = 0;
    for (std::size_t q = supportPairs_.begin(i); q < supportPairs_.end(i); ++q)
    {
        const unsigned j = supportPairs_.neighbours[q];
        const Vector<Dim> r = predictedDisplacement(i, j);
        const double r2 = r.squaredNorm(), gradFactor = supportPairs_.gradFactor[q];
        // The pair's volume: symmetric (harmonic mean) so that the matrix is; V in clear water.
        const double Vj = volumeOf(j), Vij = Vj == volume_[i] ? Vj : 2 * Vj * volume_[i] / (Vj + volume_[i]);
        double A = laplacianScale_ * 2 * Vij * gradFactor * r2 / (r2 + eta2_);  // < 0
        if (j >= nf)
        {
            // (porous: the ghost that makes kappa dp/dn stop u*.n, on the row's eps kappa)
            wallFlux += walls_.projectionFlux((porousWater ? eps[i] : 1.0) * A * rho0 / dt, uStar_[i], r, j - nf);
            continue;
        }
        // Porous zones: the projection is div(eps kappa grad p) = rho0 (div(eps u*) + d eps/dt)/dt;
        // the harmonic mean of the pair's eps kappa keeps the matrix symmetric, and every factor
        // is exactly 1 in clear water.
        if (porousWater)
        {
            const double wi = eps[i] * kappa_[i], wj = eps[j] * kappa_[j];
            A *= 2 * wi * wj / (wi + wj);
        }
        const Vector<Dim> gradW = gradFactor * r;
        divergence += porousWater ? volume_[j] * (eps[j] * uStar_[j] - eps[i] * uStar_[i]).dot(gradW)
                                  : volume_[j] * (uStar_[j] - uStar_[i]).dot(gradW);
        diagonal -= A;
        if (row_[j] >= 0) row.emplace_back(int(row_[j]), A);
        else if (isImposed(j) && surface[j] == 0) givenFlux += A * imposed_->pressure[j];  // Dirichlet p_j
    }
    if (diagonal <= 0) diagonal = 1;  // isolated from other water: keep the row regular
    row.emplace_back(int(ri), diagonal);
    sortByColumn(row);
    const int offset = matrix_.outerIndexPtr()[ri];
    for (std::size_t k = 0; k < row.size(); ++k)
    {
        matrix_.innerIndexPtr()[offset + long(k)] = row[k].first;
        matrix_.valuePtr()[offset + long(k)] = row[k].second;
    }
    // Moving grains: div(eps u) = -d eps/dt (water leaves where grains gather).
    if (in_.porosityRate) divergence += (*in_.porosityRate)[i];
    const double source = divergence / dt + (porousWater ? eps[i] : 1.0) * settings_.densityRelaxation * (1 - densityRatio_[i]) / (dt * dt);
    rhs_[ri] = -rho0 * source + wallFlux - givenFlux;
    pressure_[ri] = (*f_.p)[i];
}

template<int Dim>
void IsphSolver<Dim>::solvePressure(double dt)
{
    lastSolve_ = pressureSolver_->solve(matrix_, rhs_, pressure_);
    refuseNonFiniteSource(dt);
    if (!lastSolve_.converged && pressureSolver_->stopOnFailure())
    {
        std::ostringstream os;
        os << "the pressure solve did not converge (" << lastSolve_.solverName << ", final residual "
           << lastSolve_.finalResidual << " after " << lastSolve_.iterations
           << " iterations); raise maxIter, or set onFailure continue in system/fvSolution solvers.p";
        throw FatalError(os.str());
    }
}

template<int Dim>
void IsphSolver<Dim>::refuseNonFiniteSource(double dt) const
{
    // A non-finite residual comes from a non-finite state (a predicted velocity, a source):
    // name those particles rather than blame the solver.
    if (std::isfinite(lastSolve_.finalResidual)) return;
    std::vector<std::size_t> bad;
    for (std::size_t i = 0; i < fluid_.size(); ++i)
        if (!uStar_[i].allFinite() || !std::isfinite(densityRatio_[i]) || (row_[i] >= 0 && !std::isfinite(rhs_[row_[i]])))
            bad.push_back(i);
    stopNonFinite(bad, "predicted velocity or pressure source in", dt, *f_.x);
}

#define SPHDEM_ISPH_MEMBERS(Dim) \
    template void IsphSolver<Dim>::detectFreeSurface(); \
    template void IsphSolver<Dim>::assemblePressure(double); \
    template void IsphSolver<Dim>::solvePressure(double);
SPHDEM_FOR_BOTH_DIMENSIONS(SPHDEM_ISPH_MEMBERS)

}  // namespace sphdem
