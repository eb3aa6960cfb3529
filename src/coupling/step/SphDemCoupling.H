#pragma once
// One coupled SPH-DEM step (doc/coupling.md, "One coupled step"), driven by the coupled solver
// before the water's step:
//   1. porosity eps and its rate d eps/dt at the water particles, from the grains (GrainPorosity)
//   2. water velocity, porosity and pressure gradient at the grains -> their loads
//      (GrainFluidExchange: pressure force, drag coefficient scaled by the wetted fraction)
//   3. the DEM sub-cycles over the water's step with the drag implicit per sub-step
//   4. the drag averaged over those sub-cycles goes back to the water as an acceleration
//      (weights summing to one: the water gets exactly the opposite of the grains' drag)
// after which the ISPH step uses eps (particle volumes m / (eps rho), div(eps u) = -d eps/dt) and
// the acceleration: the coupling is a term of the water's equation (WaterTerm.H). The reaction is explicit on the water, so it bounds the water's step
// (stableDeltaT); the grains' side is implicit and bounds nothing.
// One-way coupling (coupling oneWay) does steps 2-3 only: the water keeps eps = 1 and no reaction.
// constant/couplingProperties: CouplingSettings.H; transmissive drag also reads
// constant/porosityProperties for its closure.

#include "CouplingSettings.H"
#include "drag/DragModel.H"
#include "exchange/GrainFluidExchange.H"
#include "particleSet/PorosityFloor.H"
#include "porosity/GrainPorosity.H"
#include "profiling/PhaseTimers.H"
#include "solver/DemSolver.H"
#include "terms/WaterTerm.H"

#include <filesystem>
#include <memory>
#include <string>

namespace sphdem
{

template<int Dim>
class SphDemCoupling : public WaterTerm<Dim>
{
public:
    // rho, nu: the water's; gravity for Archimedes' buoyancy (if chosen instead of -V_s grad p);
    // a periodic flow's mean pressure gradient, part of the pressure force on the grains.
    SphDemCoupling(const std::filesystem::path& caseDir, const ParticleSet<Dim>& grains, double rho, double nu,
                   const Vector<Dim>& gravity, PhaseTimers& timers,
                   const Vector<Dim>& meanPressureGradient = Vector<Dim>::Zero());

    // A fresh start: water made where grains lie carries only eps rho V of water (the grains fill
    // the rest, as setPorosity does for a fixed medium). Sets the water's porosity field and
    // scales its masses by eps; returns the number of particles inside the bed (eps < 1).
    std::size_t fillPores(ParticleSet<Dim>& water, const ParticleSet<Dim>& grains);

    // Steps 1-4 over dt. Two-way, `water` must have a porosity field (fillPores, or a restart).
    // Sort the grains (DemSolver::sortByCell) before, not inside: the loads hold their order.
    void advance(ParticleSet<Dim>& water, DemSolver<Dim>& dem, double dt);

    // The static wall particles, each filling `volume` (the water's lattice volume), so that
    // grains next to walls count as under water.
    void setWalls(const ParticleSet<Dim>* walls, double volume) { exchange_.setWalls(walls, volume); }
    bool twoWay() const { return settings_.twoWay; }
    double porosityFloor() const { return settings_.minPorosity; }

    // The water's term (valid after advance, indexed like the water; two-way only): the porosity
    // from the grains, its rate, and the drag's reaction as an acceleration. advance() brings
    // them up to date, in its place in the coupled step, so update() has nothing left to do.
    std::string name() const override { return "grainCoupling"; }
    void update(ParticleSet<Dim>&) override {}
    const PorousCoefficients<Dim>* porousMedium() const override { return settings_.twoWay ? &porous_ : nullptr; }
    const std::vector<Vector<Dim>>* acceleration() const override { return settings_.twoWay ? &acceleration_ : nullptr; }
    const std::vector<double>* porosityRate() const override { return settings_.twoWay ? &porosityRate_ : nullptr; }

    // The water's step limit from the explicit reaction: 1 / (fastest relaxation rate).
    double stableDeltaT() const;
    std::string summary() const;   // once, at the start
    std::string stepReport() const;  // per step: porosity range, water at the floor, wetted grains, drag rate

private:
    CouplingSettings settings_;
    double rho_;
    std::unique_ptr<DragModel> drag_;
    GrainPorosity<Dim> porosity_;
    GrainFluidExchange<Dim> exchange_;
    PhaseTimers& timers_;
    std::size_t tPorosity_, tExchange_;
    GrainLoads<Dim> loads_;
    std::vector<Vector<Dim>> acceleration_;
    std::vector<double> porosityRate_;
    PorousCoefficients<Dim> porous_;  // eps alone: the grains' drag arrives as the acceleration
    double dragRate_ = 0, minPorosity_ = 1;
    PorosityFloorShare atFloor_;
    std::size_t nWetted_ = 0, nGrains_ = 0;
};

extern template class SphDemCoupling<2>;
extern template class SphDemCoupling<3>;

}  // namespace sphdem
