// GAMG's hierarchy kept from step to step (PcgSolver with AggregationAmg::refresh and renumber):
// the pressure matrix changes a little each step as the particles move, and the water is sorted
// between steps, so a kept hierarchy must still solve to the tolerance, follow its rows to where
// they went, and be rebuilt when it stops fitting or the rows are new.

#include "pressureSolvers/PcgSolver.H"
#include "PoissonMatrix.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <sstream>

using namespace sphdem;
using sphdem::test::laplacian;

namespace
{

// A's couplings each scaled by 1 + amplitude u (u uniform in [-1, 1], the same for a_ij and
// a_ji, so A stays symmetric) and each diagonal changed by as much as its row's couplings: the
// matrix of the next step, after the particles moved a little.
SparseMatrix perturbed(const SparseMatrix& A, double amplitude, unsigned seed)
{
    std::vector<Eigen::Triplet<double>> t;
    std::vector<double> diagonal(std::size_t(A.rows()), 0.0);
    for (long i = 0; i < A.rows(); ++i)
        for (SparseMatrix::InnerIterator it(A, i); it; ++it)
        {
            const long j = it.index();
            if (j == i) diagonal[std::size_t(i)] += it.value();
            if (j == i) continue;
            std::mt19937 pair(seed + unsigned(std::min(i, j) * 7919 + std::max(i, j)));  // one draw per pair
            const double scaled = it.value() * (1 + amplitude * std::uniform_real_distribution<double>(-1, 1)(pair));
            diagonal[std::size_t(i)] += it.value() - scaled;  // a_ij < 0: the row sum keeps its excess
            t.emplace_back(int(i), int(j), scaled);
        }
    for (long i = 0; i < A.rows(); ++i) t.emplace_back(int(i), int(i), diagonal[std::size_t(i)]);
    SparseMatrix B(A.rows(), A.cols());
    B.setFromTriplets(t.begin(), t.end());
    return B;
}

// A with its rows and columns renumbered: row r of the result is A's row previousRow[r].
SparseMatrix renumbered(const SparseMatrix& A, const std::vector<long>& previousRow)
{
    std::vector<long> newRow(previousRow.size());
    for (std::size_t r = 0; r < previousRow.size(); ++r) newRow[std::size_t(previousRow[r])] = long(r);
    std::vector<Eigen::Triplet<double>> t;
    for (long i = 0; i < A.rows(); ++i)
        for (SparseMatrix::InnerIterator it(A, i); it; ++it)
            t.emplace_back(int(newRow[std::size_t(i)]), int(newRow[std::size_t(it.index())]), it.value());
    SparseMatrix B(A.rows(), A.cols());
    B.setFromTriplets(t.begin(), t.end());
    return B;
}

std::vector<long> shuffledRows(long n, unsigned seed)
{
    std::vector<long> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), 0L);
    std::shuffle(order.begin(), order.end(), std::mt19937(seed));
    return order;
}

std::unique_ptr<PcgSolver> gamg(const std::string& entries = "")
{
    const Dictionary d = Dictionary::parse("solver PCG; preconditioner GAMG; tolerance 1e-10; " + entries, "system/fvSolution");
    return std::make_unique<PcgSolver>(d, PcgSolver::Preconditioner::GAMG);
}

// Solves A x = b from x = 0 and checks the true residual against the tolerance.
SolverPerformance solveFromZero(PcgSolver& s, const SparseMatrix& A, const VectorX& b, VectorX& x)
{
    x = VectorX::Zero(A.rows());
    const SolverPerformance p = s.solve(A, b, x);
    EXPECT_TRUE(p.converged);
    EXPECT_LE((b - A * x).norm() / b.norm(), 1e-10 * (1 + 1e-6));
    return p;
}

}  // namespace

// Steps of 2% changes in every coupling (more than a step at Courant 0.1 moves a neighbour in
// the kernel's support), accumulating to about 5% after six: one hierarchy serves them all, at
// no more iterations than its rebuild criterion allows (1.5 times those after the build, plus one).
TEST(GamgReuse, aKeptHierarchySolvesTheNextStepsToTolerance)
{
    auto s = gamg();
    SparseMatrix A = laplacian(60);
    const VectorX b = VectorX::LinSpaced(A.rows(), 1, 2);
    VectorX x;
    const long first = solveFromZero(*s, A, b, x).iterations;
    for (unsigned step = 1; step <= 6; ++step)
    {
        A = perturbed(A, 0.02, step);
        const long iterations = solveFromZero(*s, A, b, x).iterations;
        EXPECT_LE(double(iterations), 1.5 * double(first) + 1) << "step " << step;
    }
    EXPECT_EQ(s->builds(), 1);
}

// The water sorted between steps: the same unknowns in another order. With the rows' old places
// given, the kept hierarchy is the same preconditioner in the new order, so CG takes the same
// iterations to the same solution (to round-off, the sums run in another order); not told, the
// hierarchy's aggregates are scattered over the domain and CG needs many more.
TEST(GamgReuse, theHierarchyFollowsRenumberedRows)
{
    const SparseMatrix A = laplacian(60), next = perturbed(A, 0.02, 1);
    const VectorX b = VectorX::LinSpaced(A.rows(), 1, 2);
    const std::vector<long> previousRow = shuffledRows(A.rows(), 7);
    const SparseMatrix nextRenumbered = renumbered(next, previousRow);
    VectorX bRenumbered(b.size());
    for (long r = 0; r < b.size(); ++r) bRenumbered[r] = b[previousRow[std::size_t(r)]];

    VectorX x, y, z;
    auto inOrder = gamg(), told = gamg(), notTold = gamg();
    for (PcgSolver* s : {inOrder.get(), told.get(), notTold.get()}) solveFromZero(*s, A, b, x);
    const long iterations = solveFromZero(*inOrder, next, b, x).iterations;
    told->renumberRows(previousRow);
    const long renumberedIterations = solveFromZero(*told, nextRenumbered, bRenumbered, y).iterations;
    const long scrambledIterations = solveFromZero(*notTold, nextRenumbered, bRenumbered, z).iterations;

    EXPECT_EQ(told->builds(), 1);
    EXPECT_NEAR(double(renumberedIterations), double(iterations), 1.0);
    double largest = 0;  // |y_r - x_previousRow[r]|, against the solution's scale
    for (long r = 0; r < y.size(); ++r) largest = std::max(largest, std::abs(y[r] - x[previousRow[std::size_t(r)]]));
    EXPECT_LT(largest / x.cwiseAbs().maxCoeff(), 1e-8);  // both solved to 1e-10 of |b|
    EXPECT_GT(double(scrambledIterations), 1.5 * double(iterations)) << "the test cannot tell a renumbered hierarchy from a scrambled one";
    std::cout << "iterations: " << iterations << " in order, " << renumberedIterations << " renumbered, " << scrambledIterations
              << " scrambled\n";
}

// A new row (water released by an inlet, a particle leaving the free surface) has no aggregate:
// the hierarchy is built again. So it is after a solve that took too many iterations: here the
// matrix turns strongly anisotropic (couplings along one axis 100 times weaker), which the
// isotropic aggregates cannot coarsen.
TEST(GamgReuse, newRowsOrTooManyIterationsRebuild)
{
    auto s = gamg();
    const SparseMatrix A = laplacian(60);
    const VectorX b = VectorX::LinSpaced(A.rows(), 1, 2);
    VectorX x;
    solveFromZero(*s, A, b, x);
    std::vector<long> previousRow(std::size_t(A.rows()));
    std::iota(previousRow.begin(), previousRow.end(), 0L);
    previousRow[100] = -1;
    s->renumberRows(previousRow);
    const long afterBuild = solveFromZero(*s, A, b, x).iterations;
    EXPECT_EQ(s->builds(), 2);

    SparseMatrix anisotropic = A;
    for (long i = 0; i < A.rows(); ++i)
        for (SparseMatrix::InnerIterator it(anisotropic, i); it; ++it)
            if (std::abs(it.index() - i) == 1) it.valueRef() *= 0.01, anisotropic.coeffRef(i, i) += 0.99;
    const long kept = solveFromZero(*s, anisotropic, b, x).iterations;
    EXPECT_GT(double(kept), 1.5 * double(afterBuild) + 1) << "the anisotropic matrix does not test the rebuild";
    EXPECT_EQ(s->builds(), 2);  // this solve kept it, and found it too slow
    const long rebuilt = solveFromZero(*s, anisotropic, b, x).iterations;
    EXPECT_EQ(s->builds(), 3);
    EXPECT_LT(rebuilt, kept);
}

// After every row is forgotten (all -1: the step after a write, where a restart would begin),
// the solve is a fresh solver's bit for bit, so a restarted run repeats the uninterrupted one.
TEST(GamgReuse, forgottenRowsRepeatAFreshSolveBitForBit)
{
    const SparseMatrix A = laplacian(60), next = perturbed(A, 0.02, 1), third = perturbed(next, 0.02, 2);
    const VectorX b = VectorX::LinSpaced(A.rows(), 1, 2);
    VectorX x, y;
    auto running = gamg(), restarted = gamg();
    solveFromZero(*running, A, b, x);
    solveFromZero(*running, next, b, x);
    running->renumberRows(std::vector<long>(std::size_t(A.rows()), -1));
    solveFromZero(*running, third, b, x);
    solveFromZero(*restarted, third, b, y);
    EXPECT_EQ(running->builds(), 2);
    EXPECT_EQ((x - y).cwiseAbs().maxCoeff(), 0.0);
}

// A run stopped between its scheduled writes keeps its hierarchy in the time it writes: a solver
// that reads that state solves the next renumbered step to the same bits as the one that kept
// running, without a build of its own. (The built matrix is perturbed, so that its written
// values are not integers: a value that did not read back exactly would show.)
TEST(GamgReuse, aWrittenStateContinuesBitForBit)
{
    const SparseMatrix A = perturbed(laplacian(60), 0.02, 7), next = perturbed(A, 0.02, 1), third = perturbed(next, 0.02, 2);
    const VectorX b = VectorX::LinSpaced(A.rows(), 1, 2);
    const std::vector<long> previousRow = shuffledRows(A.rows(), 3), thenRow = shuffledRows(A.rows(), 4);
    VectorX bNext(b.size()), bThird(b.size());
    for (long r = 0; r < b.size(); ++r) bNext[r] = b[previousRow[std::size_t(r)]];
    for (long r = 0; r < b.size(); ++r) bThird[r] = bNext[thenRow[std::size_t(r)]];
    const SparseMatrix nextRenumbered = renumbered(next, previousRow);
    const SparseMatrix thirdRenumbered = renumbered(renumbered(third, previousRow), thenRow);

    auto running = gamg(), continued = gamg();
    VectorX x, y;
    solveFromZero(*running, A, b, x);
    running->renumberRows(previousRow);
    solveFromZero(*running, nextRenumbered, bNext, x);
    Dictionary state;
    running->writeState(state);
    std::ostringstream written;  // through the file's text, as a continued run reads it
    state.write(written);
    continued->readState(Dictionary::parse(written.str(), "pressureSolverState"), "pressureSolverState");
    for (PcgSolver* s : {running.get(), continued.get()}) s->renumberRows(thenRow);
    solveFromZero(*running, thirdRenumbered, bThird, x);
    solveFromZero(*continued, thirdRenumbered, bThird, y);
    EXPECT_EQ(running->builds(), 1);
    EXPECT_EQ(continued->builds(), 0);  // its hierarchy is the one it read
    EXPECT_EQ((x - y).cwiseAbs().maxCoeff(), 0.0);
}

// A damaged state is refused with the file and the entry named.
TEST(GamgReuse, aDamagedStateIsRefused)
{
    auto s = gamg();
    const Dictionary bad = Dictionary::parse("GAMG { buildRows 2; buildRowStarts (0 1 2); buildColumns (0 5); buildValues (1 1); "
                                             "buildRowOf (0 1); iterationsAfterBuild 3; rebuild false; }", "0.1/water/pressureSolverState");
    try
    {
        s->readState(bad, "0.1/water/pressureSolverState");
        FAIL() << "a column outside the matrix was read";
    }
    catch (const std::exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("0.1/water/pressureSolverState"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("GAMG"), std::string::npos) << e.what();
    }
}
