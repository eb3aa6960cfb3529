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
// nothing once the sizes settle (GAMG: but for its hierarchy, built for each matrix).
//   solvers { p { solver PCG; preconditioner diagonal; tolerance 1e-8; } }
//   solvers { p { solver PCG; preconditioner GAMG; tolerance 1e-8; } }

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

private:
    std::unique_ptr<AggregationAmg> amg_;  // GAMG only
    std::vector<double> r_, z_, p_, q_, inverseDiagonal_;
    std::vector<double> partial_;  // per block of rows: its share of each dot product
};

}  // namespace sphdem
