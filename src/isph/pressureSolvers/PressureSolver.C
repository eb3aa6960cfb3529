#include "PressureSolver.H"
#include "error/FatalError.H"
#include "runTimeSelection/RunTimeSelection.H"

#include <algorithm>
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

double PressureSolver::residual(const SparseMatrix& A, const VectorX& b, const VectorX& x)
{
    const double norm = b.norm();
    return norm > 0 ? (b - A * x).norm() / norm : (A * x).norm();
}

// The one instance of each table (PressureSolver.H declares them extern).
template class RunTimeSelectionTable<PressureSolver, const Dictionary&>;
template class RunTimeSelectionTable<Tagged<PcgPreconditionerTag, PressureSolver>, const Dictionary&>;
template class RunTimeSelectionTable<Tagged<PBiCGStabPreconditionerTag, PressureSolver>, const Dictionary&>;

std::unique_ptr<PressureSolver> PressureSolver::New(const Dictionary& fvSolution, const std::string& field)
{
    const Dictionary& d = fvSolution.subDict("solvers").subDict(field);
    // OpenFOAM's GAMG is a solver; here it is one of PCG's preconditioners, as are DIC and BoomerAMG.
    const Entry* e = d.find("solver");
    const std::string name = e && !e->isDict() ? d.get<std::string>("solver") : "";
    const auto solvers = Table::names(), preconditioners = PcgPreconditioners::names();
    if (std::find(solvers.begin(), solvers.end(), name) == solvers.end()
        && std::find(preconditioners.begin(), preconditioners.end(), name) != preconditioners.end())
        throw FatalError(e->file, e->line, d.where("solver") + ": '" + name + "' is a preconditioner of PCG here, not a solver: write 'solver PCG; preconditioner "
                                               + name + ";'. Valid pressure solvers are: " + listNames(solvers));
    return Table::New("pressure solver", d, "solver", d);
}

// The Krylov solvers are their preconditioners' tables: the valid preconditioners of each are
// the ones registered for it.
addToRunTimeSelectionTable(PressureSolver::Table, "PCG", [](const Dictionary& d) {
    return PressureSolver::PcgPreconditioners::NewOrDefault("preconditioner", d, "preconditioner", "auto", d);
}, 0)
addToRunTimeSelectionTable(PressureSolver::Table, "PBiCGStab", [](const Dictionary& d) {
    return PressureSolver::PBiCGStabPreconditioners::NewOrDefault("preconditioner", d, "preconditioner", "DILU", d);
}, 1)

}  // namespace sphdem
