#include "HypreAmgSolver.H"
#include "error/FatalError.H"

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
// hypre needs MPI; a single process initialises it itself (no mpirun) and finalises it at exit.
void ensureMpi()
{
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (initialised) return;
    if (MPI_Init(nullptr, nullptr) != MPI_SUCCESS) throw FatalError("BoomerAMG: MPI could not be initialised");
    HYPRE_Init();
    std::atexit([] {
        int finalised = 0;
        MPI_Finalized(&finalised);
        if (!finalised)
        {
            HYPRE_Finalize();
            MPI_Finalize();
        }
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

SolverPerformance HypreAmgSolver::solve(const SparseMatrix& A, const VectorX& b, VectorX& x)
{
    SolverPerformance p;
    p.solverName = "PCG(BoomerAMG)";
    const long n = long(A.rows());
    if (x.size() != b.size()) x = VectorX::Zero(b.size());
    const double bNorm = b.norm();
    p.initialResidual = bNorm > 0 ? (b - A * x).norm() / bNorm : 0;
    const double target = std::max(tolerance_, relTol_ * p.initialResidual);
    if (n == 0 || p.initialResidual <= target)
    {
        p.finalResidual = p.initialResidual;
        p.converged = true;
        return p;
    }

    // The matrix and vectors in hypre's IJ form (one process: all rows are ours).
    Hypre& h = *hypre_;
    h.destroyData();
    const HYPRE_BigInt last = HYPRE_BigInt(n - 1);
    HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, last, 0, last, &h.matrix);
    HYPRE_IJMatrixSetObjectType(h.matrix, HYPRE_PARCSR);
    std::vector<HYPRE_Int> sizes(static_cast<std::size_t>(n));
    for (long r = 0; r < n; ++r) sizes[std::size_t(r)] = HYPRE_Int(A.outerIndexPtr()[r + 1] - A.outerIndexPtr()[r]);
    HYPRE_IJMatrixSetRowSizes(h.matrix, sizes.data());
    HYPRE_IJMatrixInitialize(h.matrix);
    std::vector<HYPRE_BigInt> rowIds(static_cast<std::size_t>(n)), cols(static_cast<std::size_t>(A.nonZeros()));
    for (long r = 0; r < n; ++r) rowIds[std::size_t(r)] = HYPRE_BigInt(r);
    for (long k = 0; k < long(A.nonZeros()); ++k) cols[std::size_t(k)] = HYPRE_BigInt(A.innerIndexPtr()[k]);
    HYPRE_IJMatrixSetValues(h.matrix, HYPRE_Int(n), sizes.data(), rowIds.data(), cols.data(), A.valuePtr());
    HYPRE_IJMatrixAssemble(h.matrix);
    HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, last, &h.rhs);
    HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, last, &h.solution);
    for (HYPRE_IJVector v : {h.rhs, h.solution})
    {
        HYPRE_IJVectorSetObjectType(v, HYPRE_PARCSR);
        HYPRE_IJVectorInitialize(v);
    }
    HYPRE_IJVectorSetValues(h.rhs, HYPRE_Int(n), rowIds.data(), b.data());
    HYPRE_IJVectorSetValues(h.solution, HYPRE_Int(n), rowIds.data(), x.data());
    HYPRE_IJVectorAssemble(h.rhs);
    HYPRE_IJVectorAssemble(h.solution);
    HYPRE_ParCSRMatrix parA;
    HYPRE_ParVector parB, parX;
    HYPRE_IJMatrixGetObject(h.matrix, reinterpret_cast<void**>(&parA));
    HYPRE_IJVectorGetObject(h.rhs, reinterpret_cast<void**>(&parB));
    HYPRE_IJVectorGetObject(h.solution, reinterpret_cast<void**>(&parX));

    const auto runPcg = [&](bool setupHierarchy) {
        HYPRE_Solver pcg;
        HYPRE_ParCSRPCGCreate(MPI_COMM_SELF, &pcg);
        HYPRE_PCGSetTol(pcg, target);
        HYPRE_PCGSetMaxIter(pcg, HYPRE_Int(maxIter_));
        HYPRE_PCGSetTwoNorm(pcg, 1);
        if (setupHierarchy)
        {
            h.destroyAmg();
            HYPRE_BoomerAMGCreate(&h.amg);
            HYPRE_BoomerAMGSetMaxIter(h.amg, 1);
            HYPRE_BoomerAMGSetTol(h.amg, 0);
            HYPRE_BoomerAMGSetPrintLevel(h.amg, 0);
            HYPRE_PCGSetPrecond(pcg, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                                reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), h.amg);
            ++setups_;
            h.rows = n;
        }
        else
            HYPRE_PCGSetPrecond(pcg, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                                reinterpret_cast<HYPRE_PtrToSolverFcn>(keepHierarchy), h.amg);
        HYPRE_ParCSRPCGSetup(pcg, parA, parB, parX);
        HYPRE_ParCSRPCGSolve(pcg, parA, parB, parX);
        HYPRE_Int iterations = 0;
        HYPRE_PCGGetNumIterations(pcg, &iterations);
        HYPRE_ParCSRPCGDestroy(pcg);
        if (setupHierarchy)
        {
            // Hand this matrix to the hierarchy; the next solve builds its own.
            h.hierarchyMatrix = h.matrix;
            h.matrix = nullptr;
        }
        return long(iterations);
    };
    const auto residualNow = [&] {
        HYPRE_IJVectorGetValues(h.solution, HYPRE_Int(n), rowIds.data(), x.data());
        return bNorm > 0 ? (b - A * x).norm() / bNorm : 0;
    };
    const bool fresh = !h.amg || h.rows != n;
    p.iterations = runPcg(fresh);
    p.finalResidual = residualNow();
    if (fresh) iterationsAfterSetup_ = std::max(p.iterations, 1L);
    else if (double(p.iterations) > rebuildFactor_ * double(iterationsAfterSetup_) || !(p.finalResidual <= target * (1 + 1e-6)))
    {
        // The kept hierarchy no longer fits the matrix (too many iterations, or PCG broke down
        // with it: measured once on a 200-row dam break): rebuild and go on from here.
        const long more = runPcg(true);
        p.iterations += more;
        iterationsAfterSetup_ = std::max(more, 1L);
        p.finalResidual = residualNow();
    }
    p.converged = x.allFinite() && p.finalResidual <= target * (1 + 1e-6);
    return p;
}

}  // namespace sphdem

// PCG's preconditioner BoomerAMG (rank: its place in PressureSolver.H's list).
addToRunTimeSelectionTable(sphdem::PressureSolver::PcgPreconditioners, "BoomerAMG",
    &sphdem::PressureSolver::PcgPreconditioners::construct<sphdem::HypreAmgSolver>, 4)
