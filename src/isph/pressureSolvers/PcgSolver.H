#pragma once
// Conjugate gradients for the SPH pressure matrix (symmetric positive definite, row-major), with
// the diagonal (Jacobi) preconditioner or one V-cycle of smoothed-aggregation multigrid
// (AggregationAmg, "GAMG"). The diagonal flavour is Eigen's ConjugateGradient with
// DiagonalPreconditioner written out so that every kernel of an iteration runs on all the
// threads and the vector operations are fused into two sweeps:
//   q = A p, p.q                        (one sweep of the matrix)
//   x += a p, r -= a q, z = D^-1 r, r.z, r.r   then   p = z + b p
// (GAMG: z = M^-1 r and r.z after the second sweep). Eigen's runs its products threaded only
// above 20 000 non-zeros and its vector operations (about 17 vector reads and writes per
// iteration) on one thread. Dot products are summed in fixed blocks of rows, so the result does
// not depend on the number of threads. The workspace is kept across solves, so a step allocates
// nothing once the sizes settle (GAMG: but for its hierarchy when it is built).
// GAMG keeps its hierarchy from step to step (AggregationAmg::refresh, its rows carried over
// renumberRows) and rebuilds it when a solve takes more than rebuildFactor times the iterations
// after the last build, plus one (at the 4-6 iterations of a tolerance of 1e-6 one iteration is
// jitter), or fails with it (then it rebuilds and goes on from where it stopped).
//   solvers { p { solver PCG; preconditioner diagonal; tolerance 1e-8; } }
//   solvers { p { solver PCG; preconditioner GAMG; tolerance 1e-8; rebuildFactor 1.5; } }

#include "AggregationAmg.H"
#include "PressureSolver.H"

#include <memory>
#include <vector>

namespace sphdem
{

class PcgSolver : public PressureSolver
{
public:
    enum class Preconditioner { diagonal, GAMG };
    PcgSolver(const Dictionary& dict, Preconditioner preconditioner);
    SolverPerformance solve(const SparseMatrix& A, const VectorX& b, VectorX& x) override;
    void renumberRows(const std::vector<long>& previousRow) override;
    // GAMG: the matrix its hierarchy was built from and where those rows are now, which rebuild
    // the same hierarchy; the iterations after that build and whether the last solve called a
    // rebuild.
    void writeState(Dictionary& state) const override;
    void readState(const Dictionary& state, const std::string& file) override;

    long builds() const { return builds_; }  // GAMG: hierarchies built so far

private:
    bool readyHierarchy(const SparseMatrix& M);  // GAMG: true if the kept one serves M

    std::unique_ptr<AggregationAmg> amg_;  // GAMG only
    SparseMatrix buildMatrix_;             // the matrix of the last build (its finest level until refreshed)
    std::vector<long> buildRowOf_;         // by present row: its row in buildMatrix_
    double rebuildFactor_ = 1.5;
    long builds_ = 0, iterationsAfterBuild_ = 0;
    bool rebuild_ = false;                 // the last solve took too many iterations
    std::vector<double> r_, z_, p_, q_, inverseDiagonal_;
    std::vector<double> partial_;  // per block of rows: its share of each dot product
};

}  // namespace sphdem
