// solver PCG; preconditioner auto (the default).

#include "PcgSolver.H"

#include <algorithm>

namespace sphdem
{

namespace
{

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
// maxDiagonalIterations (or fails), multigrid takes it over until the solver is told to keep
// nothing (every row new: after a scheduled write, so that a run restarted there repeats the
// uninterrupted one; a diagonal solve then tries again).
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
    void renumberRows(const std::vector<long>& previousRow) override
    {
        if (std::all_of(previousRow.begin(), previousRow.end(), [](long r) { return r < 0; })) stiff_ = false;
        for (PressureSolver* s : {diagonal_.get(), amg_.get()})
            if (s) s->renumberRows(previousRow);
    }
    // Whether multigrid has taken over, and its kept hierarchy.
    void writeState(Dictionary& state) const override
    {
        state.set("multigridTookOver", stiff_);
        if (amg_) amg_->writeState(state);
    }
    void readState(const Dictionary& state, const std::string& file) override
    {
        stiff_ = state.getOrDefault<bool>("multigridTookOver", false);
        if (!state.found("GAMG")) return;
        if (!amg_) amg_ = std::make_unique<PcgSolver>(dict_, PcgSolver::Preconditioner::GAMG);
        amg_->readState(state, file);
    }

private:
    static constexpr long maxDiagonalIterations = 50;
    Dictionary dict_;
    std::unique_ptr<PressureSolver> diagonal_, amg_;
    bool stiff_ = false;
    VectorX guess_;
};

}  // namespace

addToRunTimeSelectionTable(PressureSolver::PcgPreconditioners, "auto", &PressureSolver::PcgPreconditioners::construct<AutoSolver>, 0)

}  // namespace sphdem
