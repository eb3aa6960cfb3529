#include "PressureSolver.H"
#include "HypreAmgSolver.H"
#include "PcgSolver.H"
#include "error/FatalError.H"
#include "runTimeSelection/RunTimeSelection.H"

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>

#include <iomanip>
#include <ostream>

namespace sphdem
{

void SolverPerformance::print(std::ostream& os, const std::string& field) const
{
    os << solverName << ":  Solving for " << field << ", Initial residual = " << std::setprecision(6) << initialResidual
       << ", Final residual = " << finalResidual << ", No Iterations " << iterations << (converged ? "" : "  (NOT CONVERGED)")
       << '\n';
}

void PressureSolver::readControls(const Dictionary& d)
{
    tolerance_ = d.getCheckedOrDefault<double>("tolerance", 1e-8, [](double t) { return t > 0 && t < 1; }, "a tolerance in (0, 1)");
    relTol_ = d.getCheckedOrDefault<double>("relTol", 0.0, [](double t) { return t >= 0 && t < 1; }, "a relative tolerance in [0, 1)");
    maxIter_ = d.getCheckedOrDefault<label>("maxIter", 1000, [](label n) { return n > 0; }, "an iteration limit > 0");
    stopOnFailure_ = selectNamedOrDefault<bool>(d, "onFailure", {{"stop", true}, {"continue", false}}, "onFailure", true);
}

namespace
{

double residual(const SparseMatrix& A, const VectorX& b, const VectorX& x)
{
    const double norm = b.norm();
    return norm > 0 ? (b - A * x).norm() / norm : (A * x).norm();
}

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


// PCG with the preconditioner that measured fastest for the size of the system (2 threads, time
// per solve or pressure-solve phase; tests/benchmarks/isphBenchmark.sh for the still water blocks):
//   2D  still water 20k rows: GAMG 0.038 s (16 iterations), BoomerAMG 0.047 s (9), diagonal
//       0.083 s (419); 100k: GAMG 0.17 s (16), BoomerAMG 0.98 s, diagonal 0.78 s (972);
//       dam break to 0.2 s, 3081 rows: GAMG 8.6 s, diagonal 16.3 s, BoomerAMG 34.3 s;
//       990 rows: GAMG 2.15 s, diagonal 2.25 s; 312 rows: GAMG 0.38 s, diagonal 0.23 s;
//       gate collapse from 0.2 s (7100 rows, 304 steps): GAMG 3.1 s, BoomerAMG 10.0 s
//   3D  still water 20k rows: GAMG 0.054 s (14), diagonal 0.052 s (92), BoomerAMG 0.17 s;
//       100k: GAMG 0.46 s (16), diagonal 0.97 s (175), BoomerAMG 2.0 s
// so GAMG from 1000 rows in 2D and 20 000 in 3D, a diagonal preconditioner below. Those 3D
// figures are of still water. Where the coefficients jump, diagonal CG's iterations grow with
// the jump and the size: at half the 3D gate collapse's size (12 300 water particles at porosity
// 0.38 beside clear water) it took 93 iterations and 0.67 s per solve, BoomerAMG 9 and 0.066 s.
// At the tutorial's 7072 rows it takes 96 and costs what GAMG (12) does over 0.01 s (0.64 s
// against 0.71 s; BoomerAMG 3.7 s). So once a 3D diagonal solve needs more than
// maxDiagonalIterations (or fails), multigrid takes it over and keeps the rest of the run.
// The dimension shows in the nonzeros per row (about 20 in 2D, 70 in 3D).
class AutoSolver : public PressureSolver
{
public:
    explicit AutoSolver(const Dictionary& d) : dict_(d) { readControls(d); }
    SolverPerformance solve(const SparseMatrix& A, const VectorX& b, VectorX& x) override
    {
        const double perRow = A.rows() > 0 ? double(A.nonZeros()) / double(A.rows()) : 0;
        const bool threeD = perRow > 40;
        const bool multigrid = stiff_ || A.rows() >= (threeD ? 20000 : 1000);
        if (!multigrid)
        {
            if (!diagonal_) diagonal_ = std::make_unique<PcgSolver>(dict_, PcgSolver::Preconditioner::diagonal);
            if (threeD) guess_ = x;
            SolverPerformance p = diagonal_->solve(A, b, x);
            if (!threeD || (p.converged && p.iterations <= maxDiagonalIterations)) return p;
            stiff_ = true;
            if (p.converged) return p;
            x = guess_;  // diagonal CG gave up: multigrid solves this one too
        }
        if (!amg_) amg_ = std::make_unique<PcgSolver>(dict_, PcgSolver::Preconditioner::GAMG);
        return amg_->solve(A, b, x);
    }

private:
    static constexpr long maxDiagonalIterations = 50;
    Dictionary dict_;
    std::unique_ptr<PressureSolver> diagonal_, amg_;
    bool stiff_ = false;
    VectorX guess_;
};

}  // namespace

std::unique_ptr<PressureSolver> PressureSolver::New(const Dictionary& fvSolution, const std::string& field)
{
    const Dictionary& d = fvSolution.subDict("solvers").subDict(field);
    const std::string solver = d.get<std::string>("solver");
    const auto preconditioner = [&](const std::vector<std::string>& valid, const std::string& fallback) {
        const std::string name = d.getOrDefault<std::string>("preconditioner", fallback);
        if (std::find(valid.begin(), valid.end(), name) == valid.end())
        {
            const Entry* e = d.find("preconditioner");
            unknownSelection("preconditioner", name, valid, e->file, e->line, d.where("preconditioner"));
        }
        return name;
    };
    if (solver == "PCG")
    {
        const std::string pre = preconditioner({"auto", "diagonal", "DIC", "GAMG", "BoomerAMG", "none"}, "auto");
        using Matrix = SparseMatrix;
        if (pre == "auto") return std::make_unique<AutoSolver>(d);
        if (pre == "BoomerAMG") return std::make_unique<HypreAmgSolver>(d);
        if (pre == "GAMG") return std::make_unique<PcgSolver>(d, PcgSolver::Preconditioner::GAMG);
        if (pre == "DIC")
            return std::make_unique<IterativeSolver<Eigen::ConjugateGradient<Matrix, Eigen::Lower | Eigen::Upper,
                                                                            Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>>>>>(d, "PCG(DIC)");
        if (pre == "none")
            return std::make_unique<IterativeSolver<Eigen::ConjugateGradient<Matrix, Eigen::Lower | Eigen::Upper, Eigen::IdentityPreconditioner>>>(d, "PCG");
        return std::make_unique<PcgSolver>(d, PcgSolver::Preconditioner::diagonal);
    }
    if (solver == "PBiCGStab")
    {
        const std::string pre = preconditioner({"diagonal", "DILU"}, "DILU");
        if (pre == "DILU")
            return std::make_unique<IterativeSolver<Eigen::BiCGSTAB<SparseMatrix, Eigen::IncompleteLUT<double>>>>(d, "PBiCGStab(DILU)");
        return std::make_unique<IterativeSolver<Eigen::BiCGSTAB<SparseMatrix, Eigen::DiagonalPreconditioner<double>>>>(d, "PBiCGStab");
    }
    if (solver == "CHOLMOD") return std::make_unique<CholmodSolver>(d);
    const Entry* e = d.find("solver");
    unknownSelection("pressure solver", solver, {"PCG", "PBiCGStab", "CHOLMOD"}, e->file, e->line, d.where("solver"));
}

}  // namespace sphdem
