#pragma once
// What a contact's laws need of its two bodies that stays the same while they touch: their
// effective mass, radius and rolling inertia and, for the linear law, the dashpots. A pair of
// grains keeps it from one neighbour-list build to the next, so that its sub-steps do not repeat
// two roots and three divisions (5% of the run on the dense 3D bed of benchmarkDem).

#include "ContactModel.H"
#include "InteractionProperties.H"

#include <cmath>

namespace sphdem
{

struct ContactBodies
{
    double effectiveMass = 0;    // m1 m2 / (m1 + m2), or m1 against a wall or a held grain
    double effectiveRadius = 0;  // R1 R2 / (R1 + R2), or R1
    double rollingInertia = 0;   // I1 I2 / (I1 + I2), or I1: limits the rolling torque per step
    double etaN = 0, etaT = 0;   // the linear law's dashpots (the Hertzian ones change with the overlap)
};

template<class L>
inline ContactBodies contactBodies(double effectiveMass, double effectiveRadius, double rollingInertia,
                                   const InteractionProperties& p)
{
    ContactBodies b{effectiveMass, effectiveRadius, rollingInertia};
    if constexpr (L::normal == NormalLaw::linear)
    {
        b.etaN = 2 * p.dampingRatio * std::sqrt(effectiveMass * p.stiffness);
        b.etaT = 2 * p.dampingRatio * std::sqrt(effectiveMass * (p.tangentialStiffnessRatio * p.stiffness));
    }
    return b;
}

}  // namespace sphdem
