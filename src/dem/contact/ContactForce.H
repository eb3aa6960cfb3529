#pragma once
// The force of one contact, for every combination of laws (resolved at compile time). One
// function serves grain-grain and grain-wall contacts: the caller supplies the geometry and the
// relative motion, the law returns the force on the first body and updates the tangential spring.
//
// Conventions: n is the unit normal from body 1 towards body 2, overlap > 0 in contact,
// vRel = velocity of body 1's contact point minus body 2's, spinRel = omega_1 - omega_2.
// The dashpots take the velocity at the force's time level; the spring grows by the slip over
// the step (the half-step velocity of Verlet), which is exact for the displacement.
// Force on body 1: -F_n n + F_t; torque on body 1: (R_1 n) x F_t + M_roll; on body 2 the
// reaction (torque (R_2 n) x F_t - M_roll).

#include "ContactBodies.H"
#include "ContactModel.H"
#include "InteractionProperties.H"
#include "grains/Spin.H"

#include <algorithm>
#include <cmath>

namespace sphdem
{

template<int Dim>
struct ContactGeometry
{
    Vector<Dim> normal;
    double overlap;
    Vector<Dim> relativeVelocity;  // at the force's time level (for the dashpots)
    Vector<Dim> slipVelocity;      // over the last step, (x(n+1) - x(n)) / dt (for the tangential spring)
    Spin<Dim> relativeSpin;        // omega_1 - omega_2 without its twist about n (read by the rolling laws only)
    ContactBodies bodies;
};

template<int Dim>
struct ContactForce
{
    double normalForce;        // F_n (positive: repulsive; the dashpot may make it slightly negative)
    Vector<Dim> force;         // on body 1
    Vector<Dim> tangential;    // F_t on body 1
    Spin<Dim> rollingTorque;   // on body 1
};

// Tangential spring with history and a Coulomb cap (Cundall-Strack; Luding 2008 for the cap).
template<int Dim>
inline Vector<Dim> tangentialForce(const ContactGeometry<Dim>& c, double kt, double etaT, double limit,
                                   Vector<Dim>& spring, double dt)
{
    const Vector<Dim>& n = c.normal;
    const Vector<Dim> vt = c.relativeVelocity - c.relativeVelocity.dot(n) * n;
    // Keep the spring in the current tangent plane at its length (the contact rotates).
    const double len2 = spring.squaredNorm();
    if (len2 > 0)
    {
        spring -= spring.dot(n) * n;
        const double now2 = spring.squaredNorm();
        if (now2 > 0) spring *= std::sqrt(len2 / now2);
    }
    spring += (c.slipVelocity - c.slipVelocity.dot(n) * n) * dt;
    Vector<Dim> ft = -kt * spring - etaT * vt;
    // Compared squared: the root (a long latency on every contact) is needed only when sliding.
    if (ft.squaredNorm() > limit * limit)
    {
        // Sliding: cap at mu F_n and shorten the spring to match, so that the force stays at the
        // Coulomb limit without storing more elastic energy.
        ft *= limit / ft.norm();
        spring = kt > 0 ? Vector<Dim>(-(ft + etaT * vt) / kt) : Vector<Dim>::Zero();
    }
    return ft;
}

// The normal law's elastic force at this overlap and its dashpot coefficient, and the tangential
// spring's stiffness and damping.
struct ContactCoefficients
{
    double elasticForce = 0, etaN = 0, kt = 0, etaT = 0;
};

template<class L, int Dim>
inline ContactCoefficients contactCoefficients(const ContactGeometry<Dim>& c, const InteractionProperties& p)
{
    ContactCoefficients k;
    if constexpr (L::normal == NormalLaw::linear)
    {
        k.etaN = c.bodies.etaN;
        k.elasticForce = p.stiffness * std::max(c.overlap, 0.0);
        k.kt = p.tangentialStiffnessRatio * p.stiffness;
        k.etaT = c.bodies.etaT;
    }
    else
    {
        // Hertz F = 4/3 E* sqrt(R*) delta^3/2, contact stiffness S_n = 2 E* a, a = sqrt(R* delta);
        // Mindlin S_t = 8 G* a. Damping 2 sqrt(5/6) zeta sqrt(S m*) (Tsuji et al. 1992 as in LIGGGHTS).
        const double a = std::sqrt(c.bodies.effectiveRadius * std::max(c.overlap, 0.0));
        const double Sn = 2 * p.effectiveYoungsModulus * a;
        const double factor = 2 * std::sqrt(5.0 / 6.0) * p.dampingRatio;
        k.elasticForce = 4.0 / 3.0 * p.effectiveYoungsModulus * a * std::max(c.overlap, 0.0);
        k.etaN = factor * std::sqrt(Sn * c.bodies.effectiveMass);
        k.kt = 8 * p.effectiveShearModulus * a;
        k.etaT = factor * std::sqrt(k.kt * c.bodies.effectiveMass);
    }
    return k;
}

// A force evaluated at step n+1 acts from n+1/2 to n+3/2. A contact that begins or ends
// inside a step (at the fraction phi of it) would get a dashpot impulse off by up to half a
// step, and for heavy damping (e = 0.1) that is several percent of the restitution at
// t_c / 50. Weighting the dashpot by the time the contact really lasts in that window, and
// adding the spring impulse the kink misses, makes both exact for an overlap linear in time.
// (Hertzian spring and dashpot vanish continuously at zero overlap and need no correction.)
struct CrossingCorrection
{
    bool crossing = false;  // the contact began or ended during the step
    double dashpot = 1, springImpulse = 0;
};

template<class L, int Dim>
inline CrossingCorrection crossingCorrection(const ContactGeometry<Dim>& c, const InteractionProperties& p, double before,
                                             double dt)
{
    CrossingCorrection k;
    k.crossing = dt > 0 && (before < 0) != (c.overlap < 0);
    if (L::normal == NormalLaw::linear && k.crossing)
    {
        const double speed = std::abs(c.overlap - before) / dt;
        const double phi = c.overlap > 0 ? c.overlap / (c.overlap - before) : before / (before - c.overlap);
        k.dashpot = c.overlap > 0 ? phi + 0.5 : phi - 0.5;
        k.springImpulse = p.stiffness * speed * dt * (phi - 0.5) * (phi - 0.5) / 2;
    }
    return k;
}

// The rolling resistance's torque on body 1 under the normal force `compressive`.
template<class L, int Dim>
inline Spin<Dim> rollingTorque(const ContactGeometry<Dim>& c, const InteractionProperties& p, double compressive, double dt)
{
    if constexpr (L::rolling == RollingLaw::constantTorque)
    {
        // Constant torque mu_r R* F_n against the relative rolling. Below the spin the torque removes
        // in two steps it acts viscously, so it stops rolling without reversing it (no chatter).
        const double torque = p.rollingFriction * c.bodies.effectiveRadius * compressive;
        const double spin = spinNorm(c.relativeSpin);
        const double regular = std::max(2 * torque * dt / c.bodies.rollingInertia, 1e-300);
        return -torque / std::max(spin, regular) * c.relativeSpin;
    }
    else if constexpr (L::rolling == RollingLaw::viscous)
        return -p.rollingDamping * c.relativeSpin;
    else
        return zeroSpin<Dim>();
}

// `spring` is the tangential displacement history of this contact (zero at first touch);
// dt advances it (dt = 0 evaluates without advancing, e.g. at start-up). An overlap <= 0 is a
// contact that ended during the step: it gets its remaining normal impulse, nothing else.
template<class L, int Dim>
inline ContactForce<Dim> contactForce(const ContactGeometry<Dim>& c, const InteractionProperties& p,
                                      Vector<Dim>& spring, double dt)
{
    ContactForce<Dim> out;
    const Vector<Dim>& n = c.normal;
    const double vn = c.relativeVelocity.dot(n);  // > 0 approaching
    // Overlap at the start of the step (linear in time over one step).
    const double before = c.overlap - dt * c.slipVelocity.dot(n);
    const ContactCoefficients k = contactCoefficients<L>(c, p);
    const CrossingCorrection cross = crossingCorrection<L>(c, p, before, dt);
    out.tangential.setZero();
    out.rollingTorque = zeroSpin<Dim>();
    if (c.overlap <= 0)
    {
        // Ended during the step: the remaining normal impulse only.
        spring.setZero();
        out.normalForce = L::normal == NormalLaw::linear && cross.crossing ? cross.dashpot * k.etaN * vn + cross.springImpulse : 0.0;
        out.force = -out.normalForce * n;
        return out;
    }
    out.normalForce = k.elasticForce;
    out.normalForce += cross.dashpot * k.etaN * vn + cross.springImpulse;
    out.force = -out.normalForce * n;
    const double compressive = std::max(out.normalForce, 0.0);
    if constexpr (L::tangential != TangentialLaw::none)
    {
        out.tangential = tangentialForce(c, k.kt, k.etaT, p.friction * compressive, spring, dt);
        out.force += out.tangential;
    }
    out.rollingTorque = rollingTorque<L>(c, p, compressive, dt);
    return out;
}

}  // namespace sphdem
