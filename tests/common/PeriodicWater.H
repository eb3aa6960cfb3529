#pragma once
// A periodic box of still water for the solver's tests: n x n particles of spacing dx on a square
// lattice, the settings of a box with no walls, and a pressure solver tight enough that only the
// method's error is left.

#include "projection/IsphSolver.H"

#include <memory>

namespace sphdem::test
{

// nx x ny particles of spacing dx on a square lattice, from the origin.
inline ParticleSet<2> latticeWater(int nx, int ny, double dx, double rho)
{
    ParticleSet<2> water("water", ParticleKind::fluid);
    water.addField<Vector2>("U");
    water.addField<scalar>("p");
    auto& m = water.addField<scalar>("mass");
    water.append(std::size_t(nx * ny));
    for (int i = 0; i < nx * ny; ++i)
    {
        water.position()[std::size_t(i)] = Vector2((i % nx + 0.5) * dx, (i / nx + 0.5) * dx);
        m[std::size_t(i)] = rho * dx * dx;
    }
    return water;
}

inline ParticleSet<2> periodicWater(int n, double dx, double rho) { return latticeWater(n, n, dx, rho); }

// No shifting unless asked for: the tests compare with exact states.
inline IsphSettings<2> periodicSettings(int n, double dx, double rho, double nu, const Vector2& g, double shifting = 0)
{
    IsphSettings<2> s;
    s.rho0 = rho, s.nu = nu, s.gravity = g;
    s.shiftingCoefficient = shifting;
    Domain<2> d;
    d.lower = Vector2::Zero();
    d.upper = Vector2::Constant(n * dx);
    d.periodic = {true, true};
    s.periodicDomain = d;
    return s;
}

inline std::unique_ptr<PressureSolver> tightPcg()
{
    return PressureSolver::New(Dictionary::parse("solvers { p { solver PCG; preconditioner diagonal; tolerance 1e-12; relTol 0; } }",
                                                 "system/fvSolution"), "p");
}

}  // namespace sphdem::test
