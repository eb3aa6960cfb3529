#pragma once
// A few grains and a demProperties text, for the DEM verification tests.

#include "dictionary/Dictionary.H"
#include "profiling/PhaseTimers.H"
#include "solver/DemSolver.H"
#include "testHelpers.H"

#include <cmath>
#include <memory>
#include <string>

namespace sphdem::test
{

template<int Dim>
struct DemTestCase
{
    ParticleSet<Dim> grains{"grains", ParticleKind::grain};
    PhaseTimers timers;
    std::unique_ptr<DemSolver<Dim>> solver;

    // Adds a glass grain (2500 kg/m^3; a sphere's mass also in 2D).
    std::size_t add(const Vector<Dim>& x, double d, const Vector<Dim>& u = Vector<Dim>::Zero(), double rho = 2500)
    {
        if (grains.size() == 0)
        {
            grains.template addField<Vector<Dim>>("U");
            grains.template addField<scalar>("d");
            grains.template addField<scalar>("mass");
        }
        const std::size_t i = grains.append(1);
        grains.position()[i] = x;
        grains.template field<Vector<Dim>>("U")[i] = u;
        grains.template field<scalar>("d")[i] = d;
        grains.template field<scalar>("mass")[i] = rho * M_PI / 6 * d * d * d;
        return i;
    }

    DemSolver<Dim>& start(const std::string& demProperties, const Vector<Dim>& g = Vector<Dim>::Zero(),
                          const std::filesystem::path& caseDir = std::filesystem::temp_directory_path())
    {
        solver = std::make_unique<DemSolver<Dim>>(
            grains, DemSettings<Dim>::parse(Dictionary::parse(demProperties, "demProperties")), g, caseDir, 0.0, timers);
        return *solver;
    }

    // Fields by grain id (the solver may reorder grains).
    std::size_t index(label id) const
    {
        for (std::size_t i = 0; i < grains.size(); ++i)
            if (grains.id()[i] == id) return i;
        return std::size_t(-1);
    }
    Vector<Dim> x(label id) const { return grains.position()[index(id)]; }
    Vector<Dim> u(label id) const { return grains.template field<Vector<Dim>>("U")[index(id)]; }
    Spin<Dim> omega(label id) const { return grains.template field<Spin<Dim>>("omega")[index(id)]; }
};

inline Vector2 vec(double x, double y) { return Vector2(x, y); }
inline Vector3 vec(double x, double y, double z) { return Vector3(x, y, z); }

}  // namespace sphdem::test
