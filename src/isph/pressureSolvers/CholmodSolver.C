// solver CHOLMOD: SuiteSparse's supernodal Cholesky, direct (small 2D cases).

#include "PressureSolver.H"

#include <Eigen/CholmodSupport>

namespace sphdem
{

namespace
{

class CholmodSolver : public PressureSolver
{
public:
    explicit CholmodSolver(const Dictionary& d) { readControls(d); }
    SolverPerformance solve(const SparseMatrix& A, const VectorX& b, VectorX& x) override
    {
        SolverPerformance p;
        p.solverName = "CHOLMOD";
        if (x.size() != b.size()) x = VectorX::Zero(b.size());
        p.initialResidual = residual(A, b, x);
        const Eigen::SparseMatrix<double> columnMajor = A;
        solver_.compute(columnMajor);
        if (solver_.info() != Eigen::Success) return p;
        x = solver_.solve(b);
        p.iterations = 1;
        p.finalResidual = residual(A, b, x);
        p.converged = x.allFinite() && p.finalResidual <= std::max(tolerance_, relTol_ * p.initialResidual) * 10;
        return p;
    }

private:
    Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> solver_;
};

}  // namespace

addToRunTimeSelectionTable(PressureSolver::Table, "CHOLMOD", &PressureSolver::Table::construct<CholmodSolver>, 2)

}  // namespace sphdem
