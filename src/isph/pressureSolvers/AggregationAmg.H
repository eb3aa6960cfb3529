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
// Kept between matrices (Lagrangian rows: the aggregates are groups of particles and move with
// them): refresh() takes a new matrix of the same unknowns and renews only the finest level's
// smoother, so that a solve pays one Jacobi-diagonal sweep instead of the setup (aggregation and
// the two Galerkin products, 5.8 of a 7 ms solve on the 3081-row dam break). The V-cycle stays
// symmetric positive definite with a coarse operator of an older matrix (the smoothers
// converge and the coarse matrix is positive definite), so CG stays correct; only its
// iterations grow as the particles' neighbourhoods change, which the caller watches.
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
    // Keeps the hierarchy for A, a matrix of the unknowns of the last build (in its row order,
    // or renumbered since): the finest level becomes A with its smoother renewed, the
    // aggregates, transfers and coarser levels stay. A hierarchy of one level (A solved
    // directly) is rebuilt. A must have the hierarchy's rows().
    void refresh(const SparseMatrix& A);
    // The next matrix's row r is the present row previousRow[r]: the prolongator's rows follow.
    // If a row is new (-1) or the number of rows differs, the hierarchy is dropped (rows() = 0).
    void renumber(const std::vector<long>& previousRow);
    // Rows of the finest level (0: no hierarchy).
    long rows() const { return levels_.empty() ? 0 : long(levels_.front().inverseDiagonal.size()); }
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
    static void prepareSmoother(Level& l, const std::vector<double>& diagonal);
    void smooth(Level& l, bool zeroStart);
    void cycle(std::size_t k);

    std::vector<Level> levels_;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> coarse_;
    Eigen::VectorXd coarseRhs_;
};

}  // namespace sphdem
