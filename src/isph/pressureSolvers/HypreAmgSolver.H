#pragma once
// Conjugate gradients preconditioned by hypre's BoomerAMG (algebraic multigrid): 8-12 iterations
// whatever the size, where plain preconditioners need hundreds at a million rows. Setting up the
// hierarchy costs most of a fresh solve, so it is kept across steps (as a fixed preconditioner
// for the next matrices) and rebuilt only when the iterations grow past rebuildFactor times
// those right after the last setup, or when the rows change (in number, or renumbered: the water
// is sorted by cell before every step, so in a flowing case that is most steps; GAMG carries
// its hierarchy over a renumbering, hypre's cannot).
//   solvers { p { solver PCG; preconditioner BoomerAMG; tolerance 1e-8; rebuildFactor 1.5; } }

#include "PressureSolver.H"

#include <memory>

namespace sphdem
{

class HypreAmgSolver : public PressureSolver
{
public:
    explicit HypreAmgSolver(const Dictionary& dict);
    ~HypreAmgSolver() override;
    SolverPerformance solve(const SparseMatrix& A, const VectorX& b, VectorX& x) override;
    // The kept hierarchy is hypre's, by row index: renumbered rows need a new one.
    void renumberRows(const std::vector<long>& /*previousRow*/) override { renumbered_ = true; }

    long setups() const { return setups_; }

private:
    struct Hypre;  // hypre's objects, kept out of this header
    std::unique_ptr<Hypre> hypre_;
    double rebuildFactor_ = 1.5;
    long iterationsAfterSetup_ = 0, setups_ = 0;
    bool renumbered_ = false;
};

}  // namespace sphdem
