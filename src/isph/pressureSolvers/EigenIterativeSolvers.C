// The preconditioned Krylov solvers of Eigen: PCG with DIC or none, PBiCGStab with DILU or
// diagonal. Each solve analyses and factorises the matrix anew (the particles move).

#include "PressureSolver.H"

#include <Eigen/IterativeLinearSolvers>

namespace sphdem
{

namespace
{

template<class Solver>
class IterativeSolver : public PressureSolver
{
public:
    IterativeSolver(const Dictionary& d, std::string name) : name_(std::move(name)) { readControls(d); }

    SolverPerformance solve(const SparseMatrix& A, const VectorX& b, VectorX& x) override
    {
        SolverPerformance p;
        p.solverName = name_;
        if (x.size() != b.size()) x = VectorX::Zero(b.size());
        p.initialResidual = residual(A, b, x);
        const double target = std::max(tolerance_, relTol_ * p.initialResidual);
        if (p.initialResidual <= target)
        {
            p.finalResidual = p.initialResidual;
            p.converged = true;
            return p;
        }
        // The pattern changes every step (particles move): analyse and factorise anew.
        solver_.compute(A);
        if (solver_.info() != Eigen::Success)
        {
            p.finalResidual = p.initialResidual;
            return p;
        }
        solver_.setTolerance(target);
        solver_.setMaxIterations(maxIter_);
        x = solver_.solveWithGuess(b, x);
        p.iterations = solver_.iterations();
        p.finalResidual = residual(A, b, x);
        p.converged = solver_.info() == Eigen::Success && x.allFinite();
        return p;
    }

private:
    std::string name_;
    Solver solver_;
};

using Matrix = SparseMatrix;
using IncompleteCholesky = Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>>;

// The factory of one Eigen solver under the name it reports.
template<class Solver>
std::function<std::unique_ptr<PressureSolver>(const Dictionary&)> eigenSolver(const std::string& name)
{
    return [name](const Dictionary& d) { return std::make_unique<IterativeSolver<Solver>>(d, name); };
}

}  // namespace

addToRunTimeSelectionTable(PressureSolver::PcgPreconditioners, "DIC",
    eigenSolver<Eigen::ConjugateGradient<Matrix, Eigen::Lower | Eigen::Upper, IncompleteCholesky>>("PCG(DIC)"), 2)
addToRunTimeSelectionTable(PressureSolver::PcgPreconditioners, "none",
    eigenSolver<Eigen::ConjugateGradient<Matrix, Eigen::Lower | Eigen::Upper, Eigen::IdentityPreconditioner>>("PCG"), 5)
addToRunTimeSelectionTable(PressureSolver::PBiCGStabPreconditioners, "diagonal",
    eigenSolver<Eigen::BiCGSTAB<Matrix, Eigen::DiagonalPreconditioner<double>>>("PBiCGStab"), 0)
addToRunTimeSelectionTable(PressureSolver::PBiCGStabPreconditioners, "DILU",
    eigenSolver<Eigen::BiCGSTAB<Matrix, Eigen::IncompleteLUT<double>>>("PBiCGStab(DILU)"), 1)

}  // namespace sphdem
