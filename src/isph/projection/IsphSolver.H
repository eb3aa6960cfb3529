#pragma once
// Stabilized ISPH (Asai et al. 2012) for one water set and its walls. One step:
//  1. predictor   u* = u + dt (g + nu lap u), x* = x + dt u*       (Morris viscosity; walls mirror
//                 the velocity across the true wall surface: no-slip or slip). In porous zones
//                 (Akbari's unified equation; the particles move with the pore velocity u, carry
//                 a constant water mass m and stand for the volume m / (eps rho0))
//                 u* = (u + dt g/c_r + dt (nu_E/c_r) lap u + dt (eps K/c_r) v_s) / D,
//                 D = 1 + dt eps K/c_r, K = a + b eps |u - v_s| (point-implicit resistance);
//                 c_r, nu_E, the resistance and eps come from the water's terms (WaterTerm.H:
//                 a fixed porous medium, or the porosity from moving grains, whose drag
//                 arrives as an acceleration); without terms the step is the clear-water one
//                 bit for bit
//  2. free surface: apparent density below freeSurfaceThreshold * eps rho0; the free surface's
//                 Dirichlet condition p = 0 on the part of each particle's support it cuts away
//                 (FreeSurface.C; with the corrected gradient p = 0 on those particles)
//  3. pressure    lap p / rho0 = div u* / dt + alpha (1 - rho*/(eps rho0)) / dt^2  (alpha: densityRelaxation)
//                 (porous zones: div(eps kappa grad p) / rho0 = div(eps u*) / dt + eps alpha (...),
//                 kappa = 1 / (c_r D): the water's continuity div(eps u) = -d eps/dt, so that water
//                 entering a lower porosity expands, and water is pushed out where grains gather)
//                 walls enter as the projection's Neumann condition dp/dn = rho0/dt (u* - u_w).n
//                 through ghost pressures, so the matrix stays symmetric positive definite and a
//                 hydrostatic state is an exact discrete solution
//  4. corrector   u = u* - dt grad p / rho0, x = x_old + dt u; grad p conservative (the negative
//                 adjoint of the divergence above, walls through ghost pressures: energy-stable)
//                 or corrected (kernel-corrected over the water neighbours: exact for linear p);
//                 within half a spacing of a wall the velocity into the wall is removed; optional
//                 particle shifting (Skillen et al. 2013)
// The stages, one function each, in this order (files: Predictor.C, PressureEquation.C,
// Corrector.C, Shifting.C): beginStep -> searchNeighbours -> predict -> detectFreeSurface ->
// assemblePressure -> solvePressure -> correct -> shift -> finishStep.
// One pair search per step (with a skin) serves every sweep: the predictor reads it at x, and the
// sweeps after it read the pairs within the support at x*, kept with their kernel values
// (SupportPairs). The pair loops run on the concrete kernel type (no virtual calls).

#include "IsphConstants.H"
#include "IsphSettings.H"
#include "neighbours/SupportPairs.H"
#include "parallel/ConcurrentUnionFind.H"
#include "particleSet/ParticleSet.H"
#include "pressureSolvers/PressureSolver.H"
#include "profiling/PhaseTimers.H"
#include "terms/WaterTerm.H"
#include "walls/WallBoundary.H"

#include <algorithm>
#include <memory>
#include <vector>

namespace sphdem
{

// Water whose motion is given instead of solved: an inlet's buffer. These particles move with
// their velocity and enter the pressure equation as Dirichlet values (0 where they lie on the
// free surface), so the water beside them sees a full kernel support carrying the inflow's
// velocity and pressure. Indexed like the water set.
template<int Dim>
struct ImposedWater
{
    std::vector<char> imposed;
    std::vector<Vector<Dim>> velocity;
    std::vector<double> pressure;
};

// The solver's members are defined in one file per stage group, each of which instantiates its
// own for both dimensions: it defines SPHDEM_ISPH_MEMBERS(Dim) and calls this.
#define SPHDEM_FOR_BOTH_DIMENSIONS(members) members(2) members(3)

// Why a step stopped where it did: the limit that chose the stable step.
enum class StepLimit { none, flowCourant, waveCourant, viscous, acceleration };
const char* stepLimitName(StepLimit limit);

template<int Dim>
class IsphSolver
{
public:
    IsphSolver(ParticleSet<Dim>& fluid, const ParticleSet<Dim>* walls, const IsphSettings<Dim>& settings,
               std::unique_ptr<PressureSolver> pressureSolver, PhaseTimers& timers);

    // Advances the water by dt: the stages below in their order. Throws FatalError if the
    // pressure solve fails (and the dictionary says stop) or NonFiniteState if a velocity or
    // pressure stops being finite (naming the particles).
    void step(double dt);

    // The stages of a step, public so that each can be tested alone on a small set; a caller
    // that is not a test calls step().
    void beginStep(double dt);       // terms updated; particle volumes m / (eps rho0)
    void searchNeighbours();         // one pair list, with a skin for the move to x*
    void predict(double dt);         // u*, x* (resistance point-implicit)
    void detectFreeSurface();        // support pairs and density at x*; p = 0 rows; floating clusters pinned
    void assemblePressure(double dt);  // the pressure equation's matrix and right-hand side
    void solvePressure(double dt);   // its solution (and the failures named)
    void correct(double dt);         // p from the solution, then applyPressureGradient
    void applyPressureGradient(double dt);  // u from u* and grad p of the present p
    void shift(double dt);           // the particle shifts (Skillen et al. 2013)
    void finishStep(double dt);      // x from u and the shift; the data of the next stable step

    // The water's terms (a porous medium, the grains' coupling): kept by reference, updated at
    // the start of each step. At most one may define the porous medium.
    void addTerm(WaterTerm<Dim>& term) { terms_.push_back(&term); }

    // Reorders the water by the cells of the step's neighbour search (the same box and size) at
    // its present positions: neighbours lie near each other in memory, and each particle's water
    // neighbours are found in ascending index, so the pressure rows come out sorted (unless an
    // outlet or inlet changes the water, and so the box, before the step: then a row is sorted).
    // Between steps, before the caller makes its per-water arrays (coupling terms, imposed water).
    void sortByCell();

    // The state now written is where a restart would begin: the next step keeps nothing the
    // files do not hold (the pressure solver's preconditioner is built afresh), so that a run
    // restarted from here repeats the uninterrupted one.
    void restartPoint() { rowIds_.clear(); }
    // For a run stopped between scheduled writes (a signal, stopAt writeNow): what the pressure
    // solve keeps between steps (the rows' particle ids, the solver's own state, e.g. GAMG's
    // hierarchy), written to `file` beside the water's fields and read back by the continued
    // run, which then repeats the uninterrupted one.
    void writeSolverState(const std::filesystem::path& file) const;
    void readSolverState(const std::filesystem::path& file);

    // The largest stable step: CFL (maxCo on the flow speed; maxWaveCo of system/fvSolution on
    // flow speed plus surface-wave speed), viscous and acceleration limits; `limit` says which.
    double stableDeltaT(double maxCo, StepLimit* limit = nullptr) const;

    const SolverPerformance& lastSolve() const { return lastSolve_; }
    double spacing() const { return dx_; }
    double smoothingLength() const { return h_; }
    double supportRadius() const { return support_; }
    double maxSpeed() const { return maxSpeed_; }
    double courantNumber(double dt) const { return maxSpeed_ * dt / h_; }
    std::size_t nFreeSurface() const { return nSurface_; }
    // Sizes of the last step, for the cost report: the neighbour pairs of the water (with water
    // and walls, within the search skin; each pair of water counted under both particles) and
    // the pressure matrix's rows and non-zeros.
    std::size_t nPairs() const { return pairs_.nPairs(); }
    std::size_t nPressureRows() const { return std::size_t(matrix_.rows()); }
    std::size_t nPressureNonZeros() const { return std::size_t(matrix_.nonZeros()); }
    // What the stages leave, for their tests: u* by water particle, the pressure equation (rows
    // by pressureRow), the shifts.
    const std::vector<Vector<Dim>>& predictedVelocity() const { return uStar_; }
    const SparseMatrix& pressureMatrix() const { return matrix_; }
    const VectorX& pressureRhs() const { return rhs_; }
    long pressureRow(std::size_t i) const { return row_[i]; }
    const std::vector<Vector<Dim>>& shifts() const { return shift_; }
    // The water's kinetic plus potential energy [J] (per metre in 2D), potential counted from
    // the height `datum` along gravity; and the lowest height of water and walls.
    double mechanicalEnergy(double datum) const;
    double lowestHeight() const;
    // "particle id 12 at (0.1 0.02), |U| = 3.1 m/s": where the fastest water is.
    std::string fastestParticle() const;
    // Porous zones: the fastest decay rate (eps/c_r)(a + b|u_r|) of the last step [1/s]; an
    // explicit resistance would need dt < 2 / rate, the point-implicit one needs no limit.
    double resistanceRate() const { return resistanceRate_; }

    // Particles whose velocity and pressure are given (see ImposedWater); kept by pointer, the
    // caller refreshes it before each step (null: none).
    void setImposedWater(const ImposedWater<Dim>* imposed) { imposed_ = imposed; }

    // The water's force on each wall particle in the last step [N; 2D N/m]: the reaction of the
    // pair terms the water felt from it, so the walls' total balances the water's momentum
    // (imposed water feels no force, so it gives none; zero if water was added or removed since).
    // Pressure: the conservative gradient's ghost-pressure terms (with pressureGradient corrected
    // the walls act through no pair term, and these same terms are an estimate of their push);
    // viscous: the mirrored wall velocity's terms, at the end-of-step velocity (in a fixed porous
    // medium without the point-implicit resistance's 1/D, which also damps them there).
    void wallForces(std::vector<Vector<Dim>>& pressure, std::vector<Vector<Dim>>& viscous) const;

private:
    // The water's fields for one step (the set's own, looked up once per step).
    struct Fields
    {
        std::vector<Vector<Dim>>* x;
        std::vector<Vector<Dim>>* u;
        std::vector<scalar>* p;
        std::vector<scalar>* rho;
        std::vector<scalar>* surface;
        const std::vector<scalar>* mass;
        std::vector<scalar>* pressureNoise;
    };
    // The terms' contributions to this step, combined (null: absent).
    struct TermInput
    {
        const PorousCoefficients<Dim>* porous = nullptr;
        const std::vector<Vector<Dim>>* acceleration = nullptr;
        const std::vector<double>* porosityRate = nullptr;
    };
    template<class Kernel> void predictWith(const Kernel& kernel, double dt);
    template<class Kernel> void densityAtPrediction(const Kernel& kernel);
    void collectTerms();
    void setVolumes();
    void numberPressureRows();
    void sizePressureRows();
    void fillPressureRow(std::size_t i, double dt, std::vector<std::pair<int, double>>& unsortedRow);
    void renumberSolverRows();
    void refuseNonFiniteSource(double dt) const;
    void pressuresFromSolution();
    void measurePressureNoise();
    void liftPinnedClusters();
    void updateWaveSpeed(const std::vector<Vector<Dim>>& positions);
    void refuseNonFiniteState(double dt);
    // Throws NonFiniteState: "<n> water particle(s) of set 'w' have a non-finite <what> the step
    // of <dt> s, the first id <id> at (<its position in positions>)".
    [[noreturn]] void stopNonFinite(const std::vector<std::size_t>& bad, const std::string& what, double dt,
                                    const std::vector<Vector<Dim>>& positions) const;
    void pinFloatingClusters(std::vector<scalar>& surface);
    double missingSupportWeight(double present) const;  // the diagonal's free-surface weight of a row
    double densityError(std::size_t i) const;
    Domain<Dim> searchDomain() const;
    void buildSearchCells();  // all_ = water then walls at their positions, binned into cells_
    void refuseCoincidentWater();  // stops with the first pair of water particles at one point
    // onWall(w, term) receives each wall pair's term V_w (p_i + p_w) grad W of the sum, less its part of
    // the walls' spring taken out (wallSpringExcess); nullptr: none.
    template<class WallTerm>
    Vector<Dim> conservativeGradient(std::size_t i, double dt, WallTerm&& onWall) const;
    std::pair<double, double> wallSpringExcess(std::size_t i, double dt, const Vector<Dim>& zWater, const Vector<Dim>& zWall) const;
    Vector<Dim> correctedGradient(std::size_t i) const;
    void findNearestWalls();
    // x*_i - x*_j, the pair's displacement at the predicted positions (all_), for the sweeps over
    // supportPairs_.
    Vector<Dim> predictedDisplacement(std::size_t i, std::size_t j) const { return cells_.domain().displacement(all_[i], all_[j]); }
    bool isImposed(std::size_t i) const { return imposed_ && imposed_->imposed[i]; }
    bool porous() const { return in_.porous != nullptr; }
    double porosity(std::size_t i) const { return (*in_.porous->porosity)[i]; }
    double volumeOf(std::size_t j) const { return j < volume_.size() ? volume_[j] : volume0_; }
    // 1 / c_r and nu_E / c_r of water particle i (1 in clear water).
    double inertiaFactor(std::size_t i) const { return in_.porous && !in_.porous->inertia.empty() ? 1.0 / in_.porous->inertia[i] : 1.0; }
    double viscousFactor(std::size_t i) const
    {
        return in_.porous && !in_.porous->viscosityFactor.empty() ? in_.porous->viscosityFactor[i] * inertiaFactor(i) : inertiaFactor(i);
    }

    ParticleSet<Dim>& fluid_;
    WallBoundary<Dim> walls_;
    IsphSettings<Dim> settings_;
    std::unique_ptr<PressureSolver> pressureSolver_;
    PhaseTimers& timers_;
    std::size_t tNeighbours_, tPredictor_, tAssembly_, tSolve_, tCorrector_;
    std::vector<WaterTerm<Dim>*> terms_;
    TermInput in_;
    std::vector<Vector<Dim>> termAcceleration_;  // the sum, where more than one term gives one
    Fields f_{};

    double dx_ = 0, h_ = 0, support_ = 0, n0_ = 0, volume0_ = 0, laplacianScale_ = 1, eta2_ = 0, shiftW0_ = 0;
    double lastDt_ = 0;
    bool sortedSinceStep_ = false;  // the last step's pairs name the water's old order
    double maxSpeed_ = 0, maxAcceleration_ = 0, waveSpeed_ = 0, resistanceRate_ = 0, maxViscosityFactor_ = 1;
    std::size_t nSurface_ = 0;
    long nonFinite_ = 0;  // water whose corrected velocity is not finite (counted apart: std::max drops a NaN)
    SolverPerformance lastSolve_;
    const ImposedWater<Dim>* imposed_ = nullptr;  // null, or sized like the water (checked each step)

    // Work arrays kept between steps (no allocation once sizes settle).
    std::vector<Vector<Dim>> all_, uStar_, xOld_, shift_;
    std::vector<double> kappa_;   // porous zones: 1 / (c_r D), the pressure gradient's weight
    std::vector<double> densityRatio_;     // apparent density / its target (number density / n0 in clear water)
    std::vector<double> volume_;           // m / (eps rho0) of each water particle
    std::vector<long> row_, nearestWall_;  // row_: the pressure row of each water particle (-1: free surface)
    std::vector<int> cluster_;    // water cluster of each particle (-1: no pressure row)
    // The free surface: p = 0 on the particles flagged (hardSurface_, the corrected gradient's)
    // or on the support each row misses, with the Laplacian weight missingSupport_ of it; a
    // full lattice support's weight is latticeDiagonal_.
    bool hardSurface_ = false;
    double latticeDiagonal_ = 0;
    std::vector<double> missingSupport_, presentSupport_;  // presentSupport_: the weight of the neighbours a row has
    // The conservative gradient and its adjoint divergence, normalised on the lattice (1 with the
    // corrected gradient, whose runs stay as they were).
    double gradientScale_ = 1;
    std::vector<char> givenZero_;  // per particle: p = 0 given (a hard surface, a pinned particle)
    std::vector<char> pinned_;     // per cluster: touches no free surface, one particle pinned
    ConcurrentUnionFind clusters_;
    std::vector<char> touchesSurface_;       // per particle: a neighbour holds a given pressure
    std::vector<std::size_t> lowestInCluster_;  // per cluster: its lowest-density particle
    std::vector<double> wallGap_;
    std::vector<int> rowLength_;  // of the pressure matrix, by water particle
    // The particle id of each row of the last solve, and the work of carrying the rows over.
    std::vector<label> rowIds_, nextRowIds_;
    std::vector<long> previousRow_, rowOfId_;
    std::vector<std::size_t> sortOrder_;
    CellList<Dim> cells_;
    PairList pairs_;                 // at the step's start, within the search skin
    SupportPairs<Dim> supportPairs_;  // of pairs_, within the support at the predicted positions
    SparseMatrix matrix_;
    VectorX rhs_, pressure_;
};


}  // namespace sphdem
