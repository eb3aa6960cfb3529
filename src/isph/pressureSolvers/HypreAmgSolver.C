#include "HypreAmgSolver.H"
#include "error/FatalError.H"
#include "parallel/MpiSingleton.H"

#include <HYPRE.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <cstdlib>
#include <vector>

namespace sphdem
{

namespace
{
// hypre needs MPI; a single process initialises it itself (no mpirun). HYPRE_Finalize, registered
// after MPI's finaliser, runs before it.
void ensureMpi()
{
    static bool hypreInitialised = false;
    ensureMpiInitialised("BoomerAMG");
    if (hypreInitialised) return;
    hypreInitialised = true;
    HYPRE_Init();
    std::atexit([] {
        int finalised = 0;  // by a main that called MPI_Finalize itself (a run under mpirun)
        MPI_Finalized(&finalised);
        if (!finalised) HYPRE_Finalize();
    });
}

// Does nothing: lets PCG run with the hierarchy of an earlier matrix.
HYPRE_Int keepHierarchy(HYPRE_Solver, HYPRE_Matrix, HYPRE_Vector, HYPRE_Vector) { return 0; }
}  // namespace

struct HypreAmgSolver::Hypre
{
    HYPRE_IJMatrix matrix = nullptr;
    // BoomerAMG keeps pointers into the matrix it was set up with: that matrix lives as long as
    // its hierarchy.
    HYPRE_IJMatrix hierarchyMatrix = nullptr;
    HYPRE_IJVector rhs = nullptr, solution = nullptr;
    HYPRE_Solver amg = nullptr;
    long rows = -1;
    // The ParCSR views of matrix, rhs and solution, and the rows' global ids 0 .. n-1.
    HYPRE_ParCSRMatrix parA = nullptr;
    HYPRE_ParVector parB = nullptr, parX = nullptr;
    std::vector<HYPRE_BigInt> rowIds;

    void load(const SparseMatrix& A, const VectorX& b, const VectorX& x);
    HYPRE_ParVector loadVector(const VectorX& values, HYPRE_IJVector& v) const;
    long runPcg(double target, long maxIter, bool setupHierarchy);

    void destroyAmg()
    {
        if (amg) HYPRE_BoomerAMGDestroy(amg);
        if (hierarchyMatrix) HYPRE_IJMatrixDestroy(hierarchyMatrix);
        amg = nullptr;
        hierarchyMatrix = nullptr;
    }
    void destroyData()
    {
        if (matrix) HYPRE_IJMatrixDestroy(matrix);
        if (rhs) HYPRE_IJVectorDestroy(rhs);
        if (solution) HYPRE_IJVectorDestroy(solution);
        matrix = nullptr;
        rhs = solution = nullptr;
    }
};

HypreAmgSolver::HypreAmgSolver(const Dictionary& d) : hypre_(std::make_unique<Hypre>())
{
    readControls(d);
    rebuildFactor_ = d.getCheckedOrDefault<double>("rebuildFactor", 1.5, [](double f) { return f >= 1; }, "a factor >= 1");
    ensureMpi();
}

HypreAmgSolver::~HypreAmgSolver()
{
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (finalised) return;
    hypre_->destroyAmg();
    hypre_->destroyData();
}

namespace
{
// |b - A x| / |b| (0 for b = 0), measured as the other solvers measure it.
double relativeResidual(const SparseMatrix& A, const VectorX& b, const VectorX& x, double bNorm)
{
    return bNorm > 0 ? (b - A * x).norm() / bNorm : 0;
}
}  // namespace

// A, b and x in hypre's IJ form (one process: all rows are ours).
void HypreAmgSolver::Hypre::load(const SparseMatrix& A, const VectorX& b, const VectorX& x)
{
    destroyData();
    const long n = long(A.rows());
    const HYPRE_BigInt last = HYPRE_BigInt(n - 1);
    HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, last, 0, last, &matrix);
    HYPRE_IJMatrixSetObjectType(matrix, HYPRE_PARCSR);
    std::vector<HYPRE_Int> sizes(static_cast<std::size_t>(n));
    for (long r = 0; r < n; ++r) sizes[std::size_t(r)] = HYPRE_Int(A.outerIndexPtr()[r + 1] - A.outerIndexPtr()[r]);
    HYPRE_IJMatrixSetRowSizes(matrix, sizes.data());
    HYPRE_IJMatrixInitialize(matrix);
    rowIds.resize(static_cast<std::size_t>(n));
    std::vector<HYPRE_BigInt> cols(static_cast<std::size_t>(A.nonZeros()));
    for (long r = 0; r < n; ++r) rowIds[std::size_t(r)] = HYPRE_BigInt(r);
    for (long k = 0; k < long(A.nonZeros()); ++k) cols[std::size_t(k)] = HYPRE_BigInt(A.innerIndexPtr()[k]);
    HYPRE_IJMatrixSetValues(matrix, HYPRE_Int(n), sizes.data(), rowIds.data(), cols.data(), A.valuePtr());
    HYPRE_IJMatrixAssemble(matrix);
    HYPRE_IJMatrixGetObject(matrix, reinterpret_cast<void**>(&parA));
    parB = loadVector(b, rhs);
    parX = loadVector(x, solution);
}

// Creates `v` over all rows with `values`; returns its ParCSR view.
HYPRE_ParVector HypreAmgSolver::Hypre::loadVector(const VectorX& values, HYPRE_IJVector& v) const
{
    const HYPRE_Int n = HYPRE_Int(rowIds.size());
    HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, HYPRE_BigInt(n) - 1, &v);
    HYPRE_IJVectorSetObjectType(v, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(v);
    HYPRE_IJVectorSetValues(v, n, rowIds.data(), values.data());
    HYPRE_IJVectorAssemble(v);
    HYPRE_ParVector par;
    HYPRE_IJVectorGetObject(v, reinterpret_cast<void**>(&par));
    return par;
}

// One PCG solve of the loaded system from the loaded guess, preconditioned by a BoomerAMG
// hierarchy set up on this matrix (`setupHierarchy`) or by the one kept from an earlier matrix.
// Returns PCG's iterations.
long HypreAmgSolver::Hypre::runPcg(double target, long maxIter, bool setupHierarchy)
{
    HYPRE_Solver pcg;
    HYPRE_ParCSRPCGCreate(MPI_COMM_SELF, &pcg);
    HYPRE_PCGSetTol(pcg, target);
    HYPRE_PCGSetMaxIter(pcg, HYPRE_Int(maxIter));
    HYPRE_PCGSetTwoNorm(pcg, 1);
    if (setupHierarchy)
    {
        destroyAmg();
        HYPRE_BoomerAMGCreate(&amg);
        HYPRE_BoomerAMGSetMaxIter(amg, 1);
        HYPRE_BoomerAMGSetTol(amg, 0);
        HYPRE_BoomerAMGSetPrintLevel(amg, 0);
        HYPRE_PCGSetPrecond(pcg, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                            reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), amg);
        rows = long(rowIds.size());
    }
    else
        HYPRE_PCGSetPrecond(pcg, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                            reinterpret_cast<HYPRE_PtrToSolverFcn>(keepHierarchy), amg);
    HYPRE_ParCSRPCGSetup(pcg, parA, parB, parX);
    HYPRE_ParCSRPCGSolve(pcg, parA, parB, parX);
    HYPRE_Int iterations = 0;
    HYPRE_PCGGetNumIterations(pcg, &iterations);
    HYPRE_ParCSRPCGDestroy(pcg);
    if (setupHierarchy)
    {
        // Hand this matrix to the hierarchy; the next solve builds its own.
        hierarchyMatrix = matrix;
        matrix = nullptr;
    }
    return long(iterations);
}

SolverPerformance HypreAmgSolver::solve(const SparseMatrix& A, const VectorX& b, VectorX& x)
{
    SolverPerformance p;
    p.solverName = "PCG(BoomerAMG)";
    const long n = long(A.rows());
    if (x.size() != b.size()) x = VectorX::Zero(b.size());
    const double bNorm = b.norm();
    p.initialResidual = relativeResidual(A, b, x, bNorm);
    const double target = std::max(tolerance_, relTol_ * p.initialResidual);
    if (n == 0 || p.initialResidual <= target)
    {
        p.finalResidual = p.initialResidual;
        p.converged = true;
        return p;
    }

    Hypre& h = *hypre_;
    h.load(A, b, x);
    // Runs PCG on from the solution so far and reads it back into x with its residual.
    const auto solveOn = [&](bool setupHierarchy) {
        const long iterations = h.runPcg(target, maxIter_, setupHierarchy);
        if (setupHierarchy)
        {
            ++setups_;
            iterationsAfterSetup_ = std::max(iterations, 1L);  // the measure of "too many" later
        }
        HYPRE_IJVectorGetValues(h.solution, HYPRE_Int(n), h.rowIds.data(), x.data());
        p.finalResidual = relativeResidual(A, b, x, bNorm);
        return iterations;
    };
    const bool fresh = !h.amg || h.rows != n || renumbered_;
    renumbered_ = false;
    p.iterations = solveOn(fresh);
    // The kept hierarchy no longer fits the matrix (too many iterations, or PCG broke down with
    // it: measured once on a 200-row dam break): rebuild and go on from here.
    if (!fresh && (double(p.iterations) > rebuildFactor_ * double(iterationsAfterSetup_) || !(p.finalResidual <= target * (1 + 1e-6))))
        p.iterations += solveOn(true);
    p.converged = x.allFinite() && p.finalResidual <= target * (1 + 1e-6);
    return p;
}

}  // namespace sphdem

// PCG's preconditioner BoomerAMG (rank: its place in PressureSolver.H's list).
addToRunTimeSelectionTable(sphdem::PressureSolver::PcgPreconditioners, "BoomerAMG",
    &sphdem::PressureSolver::PcgPreconditioners::construct<sphdem::HypreAmgSolver>, 4)
