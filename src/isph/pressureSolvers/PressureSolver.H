#pragma once
// Linear solvers for the pressure Poisson equation, chosen in system/fvSolution as OpenFOAM users
// know them:  solvers { p { solver PCG; preconditioner DIC; tolerance 1e-8; relTol 0; maxIter 1000; } }
//   PCG        conjugate gradients; preconditioner auto (default: the fastest measured for the
//              size, see AutoSolver) | diagonal | DIC (incomplete Cholesky) |
//              GAMG (our smoothed-aggregation multigrid, threaded, hierarchy kept across
//              steps; AggregationAmg) |
//              BoomerAMG (hypre's algebraic multigrid, hierarchy kept across steps) | none
//   PBiCGStab  BiCGSTAB; preconditioner diagonal | DILU (incomplete LU)
//   CHOLMOD    SuiteSparse's supernodal Cholesky (direct; small 2D cases)
// Each solver and preconditioner adds itself to its table in its own file (rank: its place in the
// list above, which is the order an unknown name is answered with).
// The matrix is symmetric positive definite and row-major, so Eigen's sparse products run on all
// threads. Residuals are normalised by |b| as OpenFOAM's are by its norm factor.

#include "dictionary/Dictionary.H"
#include "runTimeSelection/RunTimeSelection.H"

#include <Eigen/Sparse>

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace sphdem
{

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;
using VectorX = Eigen::VectorXd;

// Row i of a compressed A times v (the solvers' sweeps, fused with their vector updates).
inline double rowTimes(const SparseMatrix& A, long i, const double* v)
{
    const int *outer = A.outerIndexPtr(), *column = A.innerIndexPtr();
    const double* value = A.valuePtr();
    double s = 0;
    for (int k = outer[i]; k < outer[i + 1]; ++k) s += value[k] * v[column[k]];
    return s;
}

struct SolverPerformance
{
    std::string solverName;
    double initialResidual = 0, finalResidual = 0;
    long iterations = 0;
    bool converged = false;
    // "PCG:  Solving for p, Initial residual = 1, Final residual = 9.8e-09, No Iterations 41"
    void print(std::ostream& os, const std::string& field) const;
};

// Tell apart the tables of each Krylov solver's preconditioners.
struct PcgPreconditionerTag;
struct PBiCGStabPreconditionerTag;

class PressureSolver
{
public:
    virtual ~PressureSolver() = default;

    // Solves A x = b starting from x (warm start). Does not throw on non-convergence: the caller
    // decides from the dictionary (onFailure stop|continue).
    virtual SolverPerformance solve(const SparseMatrix& A, const VectorX& b, VectorX& x) = 0;

    // The next matrix's row r is the last solve's row previousRow[r] (-1: a new row): the
    // caller says so whenever its rows stop being the last solve's unknowns in their order
    // (particles sorted, added or removed), and all -1 where the next solve must keep nothing
    // from before (a restart from a written time then repeats the run). Solvers that keep a
    // preconditioner from matrix to matrix carry it over or drop it; the others ignore this.
    virtual void renumberRows(const std::vector<long>& /*previousRow*/) {}

    // What a solver keeps from solve to solve, for a run stopped between its scheduled writes (a
    // signal, stopAt writeNow) and continued: written into a dictionary and read back, so that
    // the continued run repeats the uninterrupted one bit for bit. Solvers that keep nothing
    // write nothing; BoomerAMG's hierarchy (hypre's) is not written, so a continued run builds
    // it anew. `file` names the file for errors.
    virtual void writeState(Dictionary& /*state*/) const {}
    virtual void readState(const Dictionary& /*state*/, const std::string& /*file*/) {}

    // Reads solvers.<field> from fvSolution; an unknown solver or preconditioner lists the valid ones.
    static std::unique_ptr<PressureSolver> New(const Dictionary& fvSolution, const std::string& field);

    // solver <name>, from solvers.<field>; PCG and PBiCGStab then select from their preconditioners.
    using Table = RunTimeSelectionTable<PressureSolver, const Dictionary&>;
    using PcgPreconditioners = RunTimeSelectionTable<Tagged<PcgPreconditionerTag, PressureSolver>, const Dictionary&>;
    using PBiCGStabPreconditioners =
        RunTimeSelectionTable<Tagged<PBiCGStabPreconditionerTag, PressureSolver>, const Dictionary&>;

    bool stopOnFailure() const { return stopOnFailure_; }

protected:
    double tolerance_ = 1e-8, relTol_ = 0;
    long maxIter_ = 1000;
    bool stopOnFailure_ = true;
    void readControls(const Dictionary& dict);
    // |b - A x| / |b| (|A x| where b = 0), as the solvers report it.
    static double residual(const SparseMatrix& A, const VectorX& b, const VectorX& x);
};

extern template class RunTimeSelectionTable<PressureSolver, const Dictionary&>;
extern template class RunTimeSelectionTable<Tagged<PcgPreconditionerTag, PressureSolver>, const Dictionary&>;
extern template class RunTimeSelectionTable<Tagged<PBiCGStabPreconditionerTag, PressureSolver>, const Dictionary&>;

}  // namespace sphdem
