#pragma once
// The fixed numbers of the ISPH step, each named once with the reason for its value. The ones a
// user may need to change are settings instead (IsphSettings: maxWaveCo and the rest).

namespace sphdem::isph
{

// The pair list is built at the step's start out to this many support radii, so that it still
// holds every pair within the support at the predicted positions x* (a step moves a particle by
// at most maxCo h, and maxCo <= 0.25 keeps that inside the 10% skin of a support of 2-3 h).
inline constexpr double searchSkin = 1.1;
// Two water particles closer than this many spacings are at one point (the same water twice).
inline constexpr double coincidentDistance = 1e-6;
// eta^2 / h^2 in the Laplacian's r^2 + eta^2 (eta = 0.1 h): keeps 1/r^2 finite for close pairs.
inline constexpr double laplacianEta2 = 0.01;
// Within this many spacings of a wall surface, water does not move further into it (the
// pressure condition cannot act on free-surface particles, such as a thin front on a floor).
inline constexpr double noPenetrationGap = 0.5;
// The mirrored wall velocity beta u_i, beta = 1 + d_w / d_i: d_i is at least this many spacings
// and beta at most maxMirrorFactor, or a particle nearer the surface than the wall particle is
// beyond it would see an unbounded jump.
inline constexpr double minMirrorDistance = 0.1;
inline constexpr double maxMirrorFactor = 1.5;
// The corrected gradient's moment matrix is inverted only above this determinant: a splash with
// few neighbours has a near-singular moment, and the plain sum is used there.
inline constexpr double minMomentDeterminant = 0.1;
// Explicit viscous and acceleration step limits: dt <= 0.125 h^2 / nu and 0.25 sqrt(h / |a|).
inline constexpr double viscousStepFactor = 0.125;
inline constexpr double accelerationStepFactor = 0.25;
// A particle's shift per step, at most this many spacings.
inline constexpr double maxShift = 0.1;
// The walls' zero-order spring (IsphSolver::wallSpringExcess) may move a particle at most this many
// spacings a step. Measured on a column thrown at a wall without gravity: 0.1 and 0.03 let it
// gain energy at some Courant numbers in 0.3-0.5, 0.01 holds at every one to 0.5; calmer flows
// (the dam breaks, the still tank) never reach it before an impact.
inline constexpr double maxWallSpringShift = 0.01;

}  // namespace sphdem::isph
