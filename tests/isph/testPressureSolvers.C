// The pressure solvers of system/fvSolution on an SPD system of the pressure equation's kind
// (a 2D five-point Laplacian with Dirichlet rows removed): each recovers a known solution to its
// tolerance, and bad solver dictionaries are refused with the valid names.

#include "pressureSolvers/AggregationAmg.H"
#include "pressureSolvers/HypreAmgSolver.H"
#include "pressureSolvers/PressureSolver.H"
#include "PoissonMatrix.H"
#include "testHelpers.H"

#include <gtest/gtest.h>

#include <omp.h>

#include <sstream>

using namespace sphdem;
using sphdem::test::errorOf;
using sphdem::test::laplacian;

namespace
{

std::unique_ptr<PressureSolver> solver(const std::string& entries)
{
    static Dictionary d;
    d = Dictionary::parse("solvers { p { " + entries + " } }", "system/fvSolution");
    return PressureSolver::New(d, "p");
}

}  // namespace

TEST(PressureSolvers, everySolverRecoversTheSolution)
{
    const SparseMatrix A = laplacian(60);
    VectorX exact(A.rows());
    for (long i = 0; i < exact.size(); ++i) exact[i] = std::sin(0.01 * double(i)) + 0.5;
    const VectorX b = A * exact;
    for (const char* entries : {"solver PCG; preconditioner DIC; tolerance 1e-10;", "solver PCG; preconditioner diagonal; tolerance 1e-10;",
                                "solver PCG; preconditioner none; tolerance 1e-10;", "solver PBiCGStab; preconditioner DILU; tolerance 1e-10;",
                                "solver PBiCGStab; preconditioner diagonal; tolerance 1e-10;", "solver CHOLMOD;",
                                "solver PCG; preconditioner BoomerAMG; tolerance 1e-10;", "solver PCG; preconditioner GAMG; tolerance 1e-10;",
                                "solver PCG; tolerance 1e-10;"})
    {
        VectorX x = VectorX::Zero(b.size());
        const SolverPerformance p = solver(entries)->solve(A, b, x);
        EXPECT_TRUE(p.converged) << entries;
        // Residual 1e-10 and the condition number of this Laplacian (~1.5e3) bound the error by ~1e-6.
        EXPECT_LT((x - exact).norm() / exact.norm(), 1e-6) << entries;
        EXPECT_LE(p.finalResidual, 1e-9) << entries;
    }
}

TEST(PressureSolvers, warmStartAndLogLine)
{
    const SparseMatrix A = laplacian(30);
    const VectorX b = VectorX::Ones(A.rows());
    auto pcg = solver("solver PCG; preconditioner DIC; tolerance 1e-8;");
    VectorX x = VectorX::Zero(b.size());
    const SolverPerformance cold = pcg->solve(A, b, x);
    const SolverPerformance warm = pcg->solve(A, b, x);
    EXPECT_GT(cold.iterations, 5);
    EXPECT_EQ(warm.iterations, 0);  // already converged: no iteration
    std::ostringstream os;
    cold.print(os, "p");
    EXPECT_NE(os.str().find("PCG(DIC):  Solving for p, Initial residual = 1, Final residual = "), std::string::npos) << os.str();
    EXPECT_NE(os.str().find("No Iterations"), std::string::npos);
}

TEST(PressureSolvers, nonConvergenceIsReported)
{
    const SparseMatrix A = laplacian(40);
    VectorX x = VectorX::Zero(A.rows());
    const SolverPerformance p = solver("solver PCG; preconditioner none; tolerance 1e-12; maxIter 3; onFailure continue;")->solve(A, VectorX::Ones(A.rows()), x);
    EXPECT_FALSE(p.converged);
    EXPECT_EQ(p.iterations, 3);
    EXPECT_FALSE(solver("solver PCG; maxIter 3; onFailure continue;")->stopOnFailure());
}

TEST(PressureSolvers, badDictionariesAreRefused)
{
    std::string e = errorOf([] { solver("solver Jacobi;"); });
    EXPECT_NE(e.find("Unknown pressure solver type 'Jacobi'. Valid pressure solver types are: (PCG PBiCGStab CHOLMOD)"), std::string::npos) << e;
    // OpenFOAM's GAMG is a solver; here a preconditioner: the error says how to write it.
    e = errorOf([] { solver("solver GAMG;"); });
    EXPECT_NE(e.find("'GAMG' is a preconditioner of PCG here, not a solver: write 'solver PCG; preconditioner GAMG;'"), std::string::npos) << e;
    e = errorOf([] { solver("solver PCG; preconditioner DILU;"); });
    EXPECT_NE(e.find("Unknown preconditioner type 'DILU'. Valid preconditioner types are: (auto diagonal DIC GAMG BoomerAMG none)"), std::string::npos) << e;
    e = errorOf([] { solver("solver PCG; tolerance 2;"); });
    EXPECT_NE(e.find("entry 'solvers.p.tolerance': expected a tolerance in (0, 1), found 2"), std::string::npos) << e;
    e = errorOf([] { solver("solver PCG; onFailure ignore;"); });
    EXPECT_NE(e.find("Unknown onFailure type 'ignore'. Valid onFailure types are: (stop continue)"), std::string::npos) << e;
}

// Multigrid's point: the iterations stay flat as the system grows (diagonal CG's grow as the
// number of rows per side: about 8 times from 50^2 to 400^2 rows). Smoothed aggregation's V-cycle
// contracts the error by a factor that does not depend on the spacing, so at most a few more
// iterations at 64 times the rows; 30 is twice what it takes here.
TEST(PressureSolvers, gamgIterationsDoNotGrowWithTheSystem)
{
    long iterations[2] = {0, 0};
    int k = 0;
    for (const int n : {50, 400})
    {
        const SparseMatrix A = laplacian(n);
        VectorX x = VectorX::Zero(A.rows());
        const SolverPerformance p = solver("solver PCG; preconditioner GAMG; tolerance 1e-8;")->solve(A, VectorX::Ones(A.rows()), x);
        ASSERT_TRUE(p.converged) << n;
        EXPECT_EQ(p.solverName, "PCG(GAMG)");
        EXPECT_LT(p.iterations, 30) << n;
        iterations[k++] = p.iterations;
    }
    EXPECT_LE(double(iterations[1]), 1.5 * double(iterations[0]) + 2) << iterations[0] << " then " << iterations[1];
    std::cout << "GAMG: " << iterations[0] << " iterations at 2500 rows, " << iterations[1] << " at 160 000\n";
}

// Each row of the V-cycle is one thread's and the dot products are summed in fixed blocks: a
// restart on another thread count repeats the run bit for bit.
TEST(PressureSolvers, gamgGivesTheSameBitsOnAnyThreadCount)
{
    const SparseMatrix A = laplacian(200);  // 40 000 rows: threaded with the test suite's sleeping threads too
    const VectorX b = VectorX::LinSpaced(A.rows(), 1, 2);
    VectorX x[2];
    const int before = omp_get_max_threads();
    for (int threads : {1, 2})
    {
        omp_set_num_threads(threads);
        x[threads - 1] = VectorX::Zero(A.rows());
        EXPECT_TRUE(solver("solver PCG; preconditioner GAMG; tolerance 1e-10;")->solve(A, b, x[threads - 1]).converged);
    }
    omp_set_num_threads(before);
    EXPECT_EQ((x[0] - x[1]).cwiseAbs().maxCoeff(), 0.0);
}

// The hierarchy of a 2D Laplacian: aggregates of a point and its four strong neighbours coarsen
// by about 5 per level, so 160 000 rows reach the 300-row direct solve in four or five levels,
// and the coarse matrices add a fraction of the fine one's non-zeros (operator complexity; about
// 1.2 for the SPH matrices). Above 1.5 the cycles would cost what the coarsening saves.
TEST(PressureSolvers, gamgHierarchyCoarsensGeometrically)
{
    const SparseMatrix A = laplacian(400);
    AggregationAmg amg;
    amg.build(A);
    EXPECT_GE(amg.nLevels(), 4u);
    EXPECT_LE(amg.nLevels(), 6u);
    EXPECT_LT(amg.operatorComplexity(), 1.5);
    std::cout << amg.nLevels() << " levels, operator complexity " << amg.operatorComplexity() << "\n";
}

TEST(PressureSolvers, boomerAmgKeepsItsHierarchyAcrossSteps)
{
    // Matrices that change a little from step to step (as particles move) reuse one hierarchy;
    // a change of size rebuilds it.
    const Dictionary d = Dictionary::parse("solvers { p { solver PCG; preconditioner BoomerAMG; tolerance 1e-8; rebuildFactor 2; } }", "fvSolution");
    auto base = PressureSolver::New(d, "p");
    auto* amg = dynamic_cast<HypreAmgSolver*>(base.get());
    ASSERT_NE(amg, nullptr);
    SparseMatrix A = laplacian(80);
    const VectorX b = VectorX::Ones(A.rows());
    long first = 0;
    for (int step = 0; step < 5; ++step)
    {
        for (long k = 0; k < A.nonZeros(); ++k)
            if (A.valuePtr()[k] > 0) A.valuePtr()[k] *= 1.002;  // a slightly stiffer diagonal each step
        VectorX x = VectorX::Zero(b.size());
        const SolverPerformance p = base->solve(A, b, x);
        ASSERT_TRUE(p.converged) << "step " << step;
        if (step == 0) first = p.iterations;
        // Multigrid: a handful of iterations (PCG with a diagonal needs ~200 here); a kept
        // hierarchy may need up to rebuildFactor times more before it is rebuilt (measured
        // 7, 10, 13, 14, then a rebuild).
        EXPECT_LT(p.iterations, 2 * first + first + 2) << "step " << step;
    }
    // Kept for most steps (five solves, at most two setups), rebuilt when the size changes.
    EXPECT_LE(amg->setups(), 2);
    const long before = amg->setups();
    const SparseMatrix smaller = laplacian(40);
    VectorX x = VectorX::Zero(smaller.rows());
    EXPECT_TRUE(base->solve(smaller, VectorX::Ones(smaller.rows()), x).converged);
    EXPECT_EQ(amg->setups(), before + 1);
}

// PCG auto in 3D (over 40 nonzeros per coupled row): diagonal CG while it needs at most 50
// iterations, GAMG from the solve that needs more, for the rest of the run. The system: a
// 14^3 lattice coupled to every site within 2.6 spacings (72 neighbours, as an SPH pressure
// matrix), coefficients varying by 1e4 from site to site (porosity and resistance), free only at
// one face (the free surface) so that diagonal CG needs far more than 50 iterations.
TEST(PressureSolvers, autoTakesMultigridWhenDiagonalCgStruggles3D)
{
    const int n = 14;
    const auto id = [n](int i, int j, int k) { return (i * n + j) * n + k; };
    std::vector<double> coefficient(std::size_t(n * n * n));
    for (std::size_t q = 0; q < coefficient.size(); ++q) coefficient[q] = std::pow(10.0, 4 * std::sin(1.7 * double(q) * double(q)) / 2);
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k)
            {
                const double ci = coefficient[std::size_t(id(i, j, k))];
                double diagonal = i == n - 1 ? ci : 0.0;  // the free face: p = 0 beyond it
                for (int a = -2; a <= 2; ++a)
                    for (int b = -2; b <= 2; ++b)
                        for (int c = -2; c <= 2; ++c)
                        {
                            const double r = std::sqrt(double(a * a + b * b + c * c));
                            if (r == 0 || r > 2.6 || i + a < 0 || i + a >= n || j + b < 0 || j + b >= n || k + c < 0 || k + c >= n) continue;
                            const double cj = coefficient[std::size_t(id(i + a, j + b, k + c))];
                            const double w = 2 * ci * cj / (ci + cj) / (r * r);
                            t.emplace_back(id(i, j, k), id(i + a, j + b, k + c), -w);
                            diagonal += w;
                        }
                t.emplace_back(id(i, j, k), id(i, j, k), diagonal);
            }
    SparseMatrix A(n * n * n, n * n * n);
    A.setFromTriplets(t.begin(), t.end());
    const VectorX b = VectorX::Ones(A.rows());
    const auto s = solver("solver PCG; preconditioner auto; tolerance 1e-10; maxIter 2000;");
    VectorX x = VectorX::Zero(b.size());
    const SolverPerformance first = s->solve(A, b, x);
    EXPECT_EQ(first.solverName, "PCG");
    EXPECT_GT(first.iterations, 50);
    x.setZero();
    const SolverPerformance second = s->solve(A, b, x);
    EXPECT_EQ(second.solverName, "PCG(GAMG)");
    EXPECT_TRUE(second.converged);
    EXPECT_LT(second.iterations, first.iterations);
    std::cout << "diagonal CG " << first.iterations << " iterations, then GAMG " << second.iterations << "\n";
    // Told to keep nothing (every row new, as after a scheduled write), it starts as a fresh
    // solver does, so that a run restarted there repeats the uninterrupted one.
    s->renumberRows(std::vector<long>(std::size_t(A.rows()), -1));
    x.setZero();
    const SolverPerformance third = s->solve(A, b, x);
    EXPECT_EQ(third.solverName, first.solverName);
    EXPECT_EQ(third.iterations, first.iterations);
}

// Every solver and preconditioner adds itself from its own file, with its place in the list;
// each solver's preconditioners are its own table.
TEST(PressureSolvers, solversAndPreconditionersAreTheRegisteredTables)
{
    EXPECT_EQ(PressureSolver::Table::names(), (std::vector<std::string>{"PCG", "PBiCGStab", "CHOLMOD"}));
    EXPECT_EQ(PressureSolver::PcgPreconditioners::names(),
              (std::vector<std::string>{"auto", "diagonal", "DIC", "GAMG", "BoomerAMG", "none"}));
    EXPECT_EQ(PressureSolver::PBiCGStabPreconditioners::names(), (std::vector<std::string>{"diagonal", "DILU"}));
    std::string e = errorOf([] { solver("solver PBiCGStab; preconditioner DIC;"); });
    EXPECT_NE(e.find("Valid preconditioner types are: " + listNames(PressureSolver::PBiCGStabPreconditioners::names())),
              std::string::npos) << e;
    e = errorOf([] { solver("solver pcg;"); });
    EXPECT_NE(e.find("(did you mean 'PCG'?). Valid pressure solver types are: " + listNames(PressureSolver::Table::names())),
              std::string::npos) << e;
}
