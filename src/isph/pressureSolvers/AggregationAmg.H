#pragma once
// Smoothed-aggregation algebraic multigrid (Vanek, Mandel & Brezina 1996) as a preconditioner for
// conjugate gradients on the pressure matrix (symmetric positive definite, an M-matrix: negative
// off-diagonals, rows summing to >= 0). One V-cycle from z = 0 is M^-1 r.
// Setup per level:
//   strength   j is a strong neighbour of i if |a_ij| >= theta max_k |a_ik| (theta = 0.5);
//   aggregates each seed whose strong neighbours are all free takes them; what is left joins the
//              aggregate it is most strongly tied to (or seeds its own);
//   prolongator P = (I - w D_F^-1 A_F) P_tent: P_tent the aggregates' indicator (the constant is
//              the null space), A_F the matrix with weak entries lumped onto the diagonal,
//              w = 4 / (3 rho(D_F^-1 A_F)), rho bounded by Gershgorin;
//   coarse     A_c = P^T A P, down to coarseSize rows, solved there by a sparse Cholesky.
// Smoothing: one damped Jacobi sweep, w = 1.6 / rho(D^-1 A), before and after the coarse
// correction, which keeps the V-cycle symmetric (as CG needs). The smoothing, residuals and
// transfers run on all threads; each row is one thread's, so the result does not depend on the
// number of threads.
// Why our own: Debian's hypre has no OpenMP, and its BoomerAMG setup (extended+i interpolation)
// took 20 of a 30 ms solve on the 2D gate collapse's 7100-row matrix, every step.

#include "PressureSolver.H"

#include <Eigen/SparseCholesky>

#include <vector>

namespace sphdem
{

class AggregationAmg
{
public:
    // Builds the hierarchy of A (kept by reference as the finest level: it must outlive apply()).
    void build(const SparseMatrix& A);
    // z = M^-1 r (one V-cycle); r and z have A's rows.
    void apply(const double* r, double* z);

    std::size_t nLevels() const { return levels_.size(); }
    // Non-zeros of all levels over those of the finest.
    double operatorComplexity() const;

private:
    struct Level
    {
        const SparseMatrix* A = nullptr;  // the finest: the caller's; coarser: `own`
        SparseMatrix own;
        SparseMatrix P, R;                // to this level from the next coarser, and back (R = P^T)
        std::vector<double> inverseDiagonal;
        double rho = 0;                   // bound of the spectral radius of D^-1 A
        std::vector<double> x, b, residual;  // V-cycle work
    };
    void smooth(Level& l, bool zeroStart);
    void cycle(std::size_t k);

    std::vector<Level> levels_;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> coarse_;
    Eigen::VectorXd coarseRhs_;
};

}  // namespace sphdem
