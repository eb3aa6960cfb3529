// The ISPH step's assemblePressure and solvePressure (IsphSolver.H): the pressure equation mixing
// the divergence-free and density-invariance conditions,
//     lap p / rho0 = div u* / dt + alpha (1 - rho* / (eps rho0)) / dt^2,
// (porous zones: div(eps kappa grad p) / rho0 = (div(eps u*) + d eps/dt) / dt + eps alpha (...)),
// walls as its Neumann condition through ghost pressures, the free surface as the Dirichlet
// condition of the support it misses (FreeSurface.C), and its solution.

#include "IsphSolver.H"
#include "error/FatalError.H"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sphdem
{

namespace
{
// A pressure row's entries, written straight into the CSR arrays in the order the pairs give
// them: the water sorted by cell lists its neighbours in ascending index, so a row comes sorted,
// and its diagonal takes the slot before its first larger column. A row that does not come
// sorted (across a periodic seam, water not sorted) is sorted when it is complete (finish).
// Before, every row went through a buffer and a sort: 6% of a 2D dam break's step.
class CsrRowWriter
{
public:
    CsrRowWriter(int* columns, double* values, int diagonalColumn)
        : columns_(columns), values_(values), diagonalColumn_(diagonalColumn)
    {}

    void add(int column, double value)
    {
        if (diagonalSlot_ < 0 && column > diagonalColumn_) diagonalSlot_ = k_++;
        sorted_ = sorted_ && column >= last_;
        last_ = column;
        columns_[k_] = column;
        values_[k_] = value;
        ++k_;
    }

    void finish(double diagonal, std::vector<std::pair<int, double>>& buffer)
    {
        if (diagonalSlot_ < 0) diagonalSlot_ = k_++;
        columns_[diagonalSlot_] = diagonalColumn_;
        values_[diagonalSlot_] = diagonal;
        if (sorted_) return;
        buffer.clear();
        for (int k = 0; k < k_; ++k)
            if (k != diagonalSlot_) buffer.emplace_back(columns_[k], values_[k]);
        const auto byColumn = [](const auto& a, const auto& b) { return a.first < b.first; };
        std::sort(buffer.begin(), buffer.end(), byColumn);
        buffer.insert(std::upper_bound(buffer.begin(), buffer.end(), std::pair<int, double>(diagonalColumn_, 0.0), byColumn),
                      {diagonalColumn_, diagonal});
        for (int k = 0; k < k_; ++k) columns_[k] = buffer[std::size_t(k)].first, values_[k] = buffer[std::size_t(k)].second;
    }

private:
    int* columns_;
    double* values_;
    int diagonalColumn_, diagonalSlot_ = -1, k_ = 0, last_ = -1;
    bool sorted_ = true;
};
}  // namespace

template<int Dim>
void IsphSolver<Dim>::assemblePressure(double dt)
{
    numberPressureRows();
    sizePressureRows();
    const std::size_t nf = fluid_.size();
    static thread_local std::vector<std::pair<int, double>> threadRow;  // each thread's buffer for a row that comes unsorted
#pragma omp parallel for schedule(static)
    for (long li = 0; li < long(nf); ++li)
        if (row_[std::size_t(li)] >= 0) fillPressureRow(std::size_t(li), dt, threadRow);
}

template<int Dim>
void IsphSolver<Dim>::numberPressureRows()
{
    // Rows for the water whose pressure is not given (imposed water, a pinned particle, and with
    // the hard surface the free surface have theirs). Tried and not kept: rows kept for the
    // particles of a hard surface, decoupled, so that the size stays and BoomerAMG keeps its
    // hierarchy between steps: over the 2D gate collapse to 1 s the kept hierarchies cost more
    // iterations than the setups they saved (pressure solve 545 s against 325 s).
    const std::size_t nf = fluid_.size();
    const auto& surface = *f_.surface;
    row_.assign(nf, -1);
    long rows = 0;
    nSurface_ = 0;
    for (std::size_t i = 0; i < nf; ++i)
    {
        if (surface[i] > 0) ++nSurface_;
        if (!givenZero_[i] && !isImposed(i)) row_[i] = rows++;
    }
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
void IsphSolver<Dim>::fillPressureRow(std::size_t i, double dt, std::vector<std::pair<int, double>>& unsortedRow)
{
    const std::size_t nf = fluid_.size();
    const double rho0 = settings_.rho0;
    const auto& surface = *f_.surface;
    const bool porousWater = porous();
    const double* eps = porousWater ? in_.porous->porosity->data() : nullptr;  // read once, not per pair
    const long ri = row_[i];
    const int offset = matrix_.outerIndexPtr()[ri];
    CsrRowWriter out(matrix_.innerIndexPtr() + offset, matrix_.valuePtr() + offset, int(ri));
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
        if (row_[j] >= 0) out.add(int(row_[j]), A);
        else if (isImposed(j) && surface[j] == 0) givenFlux += A * imposed_->pressure[j];  // Dirichlet p_j
    }
    // The free surface's Dirichlet condition on the support this row misses (FreeSurface.C).
    diagonal += (porousWater ? eps[i] * kappa_[i] : 1.0) * missingSupport_[i];
    if (diagonal <= 0) diagonal = 1;  // isolated from other water: keep the row regular
    out.finish(diagonal, unsortedRow);
    divergence *= gradientScale_;  // the SPH sum's lattice normalisation (the gradient's adjoint)
    // Moving grains: div(eps u) = -d eps/dt (water leaves where grains gather).
    if (in_.porosityRate) divergence += (*in_.porosityRate)[i];
    const double source = divergence / dt + (porousWater ? eps[i] : 1.0) * settings_.densityRelaxation * densityError(i) / (dt * dt);
    rhs_[ri] = -rho0 * source + wallFlux - givenFlux;
    pressure_[ri] = (*f_.p)[i];
}

template<int Dim>
void IsphSolver<Dim>::renumberSolverRows()
{
    // The pressure solver may keep its preconditioner from the last solve (GAMG's hierarchy):
    // it is told where that solve's unknowns went, by particle id, since the water is sorted
    // between steps, outlets and inlets remove and add water, and rows come and go with the
    // given pressures. The ids of a set count the particles ever made of it from 0, so a
    // table by id is small.
    const std::vector<label>& id = fluid_.id();
    nextRowIds_.resize(std::size_t(rhs_.size()));
    for (std::size_t i = 0; i < fluid_.size(); ++i)
        if (row_[i] >= 0) nextRowIds_[std::size_t(row_[i])] = id[i];
    if (nextRowIds_ == rowIds_) return;  // the same unknowns in the same order
    previousRow_.assign(nextRowIds_.size(), -1);
    if (!rowIds_.empty())
    {
        const auto [lo, hi] = std::minmax_element(rowIds_.begin(), rowIds_.end());
        const label first = *lo;
        rowOfId_.assign(std::size_t(*hi - first + 1), -1);
        for (std::size_t r = 0; r < rowIds_.size(); ++r) rowOfId_[std::size_t(rowIds_[r] - first)] = long(r);
        for (std::size_t r = 0; r < nextRowIds_.size(); ++r)
        {
            const label k = nextRowIds_[r] - first;
            if (k >= 0 && k < label(rowOfId_.size())) previousRow_[r] = rowOfId_[std::size_t(k)];
        }
    }
    pressureSolver_->renumberRows(previousRow_);
    rowIds_.swap(nextRowIds_);
}

template<int Dim>
void IsphSolver<Dim>::writeSolverState(const std::filesystem::path& file) const
{
    Dictionary d = Dictionary::withHeader("pressureSolverState");
    d.set("rowIds", rowIds_);  // the particle of each row of the last solve
    pressureSolver_->writeState(d);
    d.writeFile(file);
}

template<int Dim>
void IsphSolver<Dim>::readSolverState(const std::filesystem::path& file)
{
    const Dictionary d = Dictionary::read(file);
    rowIds_ = d.get<std::vector<label>>("rowIds");
    pressureSolver_->readState(d, file.string());
}

template<int Dim>
void IsphSolver<Dim>::solvePressure(double dt)
{
    renumberSolverRows();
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
    template void IsphSolver<Dim>::assemblePressure(double); \
    template void IsphSolver<Dim>::solvePressure(double); \
    template void IsphSolver<Dim>::writeSolverState(const std::filesystem::path&) const; \
    template void IsphSolver<Dim>::readSolverState(const std::filesystem::path&);
SPHDEM_FOR_BOTH_DIMENSIONS(SPHDEM_ISPH_MEMBERS)

}  // namespace sphdem
