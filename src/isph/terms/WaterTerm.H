#pragma once
// What a scene adds to the water's equation besides gravity, viscosity and pressure: a fixed
// porous medium, the grains of a coupled run. A term owns its per-particle values and hands the
// solver typed arrays, indexed like the water, before each step; the solver combines them in its
// stages (the predictor, the pressure equation, the corrector) and never learns which term gave
// them, as OpenFOAM's porosityModel::addResistance owns its term and the solver never sees a
// porosity. The arrays are read inside pair loops, so the interface stays above them: one
// virtual call per term and step, none per particle.

#include "particleSet/ParticleSet.H"

#include <string>
#include <vector>

namespace sphdem
{

// Akbari's unified equation at each water particle (doc/porousFlow.md):
//     c_r du/dt = -grad p / rho + g + nu_E lap u - (a + b |u_r|) u_r,   u_r = eps (u - v_s),
// continuity div(eps u) = -d eps/dt. An empty array means the clear-water value (c_r = 1,
// nu_E = nu, no resistance, v_s = 0): porosity from moving grains has eps alone, their drag
// arriving as an acceleration.
template<int Dim>
struct PorousCoefficients
{
    const std::vector<double>* porosity = nullptr;   // eps, the water set's porosity field (its one copy)
    std::vector<double> inertia;                     // c_r = 1 + C_A (1 - eps)/eps
    std::vector<double> viscosityFactor;             // nu_E / nu
    std::vector<double> linearResistance;            // a [1/s]
    std::vector<double> quadraticResistance;         // b [1/m]
    std::vector<Vector<Dim>> solidVelocity;          // v_s [m/s] (with the resistance; zero for a fixed medium)
    double maxViscosityRatio = 1;                    // the largest nu_E / (c_r nu), for the viscous step limit

    bool hasResistance() const { return !linearResistance.empty(); }
};

template<int Dim>
class WaterTerm
{
public:
    virtual ~WaterTerm() = default;
    virtual std::string name() const = 0;

    // At the start of each water step, for the water as it is then (after the open boundaries
    // and the grains have moved): bring the term's arrays up to date and sized like the water.
    virtual void update(ParticleSet<Dim>& water) = 0;

    // The porous medium the water flows through, if this term defines it (at most one term may).
    virtual const PorousCoefficients<Dim>* porousMedium() const { return nullptr; }
    // An explicit acceleration [m/s^2] per water particle, in the predictor (null: none).
    virtual const std::vector<Vector<Dim>>* acceleration() const { return nullptr; }
    // The porosity's rate of change d eps/dt [1/s] per water particle, the continuity's source
    // (null: none).
    virtual const std::vector<double>* porosityRate() const { return nullptr; }
};

}  // namespace sphdem
