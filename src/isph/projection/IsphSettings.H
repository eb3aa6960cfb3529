#pragma once
// Settings of the stabilized ISPH water solver, from the case:
//   constant/transportProperties   rho, nu
//   constant/g                     gravity
//   system/sphSchemes              kernel, smoothingLengthRatio
//   system/fvSolution  ISPH { densityRelaxation 0.01; freeSurfaceThreshold 0.95;
//                             wallCondition noSlip; shiftingCoefficient 2;
//                             pressureGradient conservative; maxWaveCo 0.1; }
//   constant/domainProperties      (optional) periodic directions: min, max, periodic (x);
//                                  meanPressureGradient (0 -1e4) [Pa/m]: the mean gradient that
//                                  drives a periodic flow (along periodic directions only; the
//                                  pressure solved for is the periodic rest), as the pressure drop
//                                  per length of a long channel or of a permeameter

#include "case/CaseSettings.H"
#include "neighbours/Domain.H"

#include <filesystem>
#include <optional>

namespace sphdem
{

enum class WallCondition { noSlip, slip };
// The pressure gradient of the corrector: conservative (symmetric, energy-stable; for flows with
// impacts, splashes and long runs) or corrected (consistent for linear fields; exact still water).
enum class PressureGradient { conservative, corrected };


template<int Dim>
struct IsphSettings
{
    double rho0 = 1000, nu = 1e-6;
    Vector<Dim> gravity = Vector<Dim>::Zero();
    KernelSettings kernel;
    // Weight of the density-invariance condition in the pressure equation (0: divergence-free only).
    double densityRelaxation = 0.01;
    // A particle whose number density falls below this fraction of the bulk value is on the free
    // surface (Dirichlet p = 0).
    double freeSurfaceThreshold = 0.95;
    WallCondition wall = WallCondition::noSlip;
    PressureGradient pressureGradient = PressureGradient::conservative;
    // Particle shifting (Skillen et al. 2013): dr = -A h |u| dt grad C, tangential at the free
    // surface; A = shiftingCoefficient, 0 switches it off.
    double shiftingCoefficient = 2;
    // The Courant number of the flow speed plus the surface-wave speed sqrt(g depth), a bound on
    // the step besides controlDict's maxCo (which bounds it too): the free surface moves
    // explicitly. Measured on a still tank (40 particles deep, h = 1.3 dx), maxCo and this set
    // alike: with `corrected`'s hard surface (p = 0 on the flagged particles) 0.2 lets a sloshing
    // mode grow (max |U| 0.0017% of sqrt(gH) at 0.1, 0.24% at 0.2, 22% at 0.4 after 1 s); the
    // missing support's condition of `conservative` is continuous, and 0.4 moves it no more than
    // 0.1 does. Hence the default: 0.1 for `corrected`, no bound of its own (1) otherwise.
    double maxWaveCourant = 1;
    static double defaultMaxWaveCourant(PressureGradient gradient) { return gradient == PressureGradient::corrected ? 0.1 : 1; }
    std::optional<Domain<Dim>> periodicDomain;
    Vector<Dim> meanPressureGradient = Vector<Dim>::Zero();

    static IsphSettings read(const std::filesystem::path& caseDir);
};

extern template struct IsphSettings<2>;
extern template struct IsphSettings<3>;

}  // namespace sphdem
