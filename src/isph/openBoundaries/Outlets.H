#pragma once
// Outlet zones: water that enters one leaves the case, so that an overflow can run as long as
// the experiment. constant/openBoundaries (optional):
//     outlets
//     {
//         downstream { geometry { type box; min (1.9 -1); max (2.1 1); } }
//     }
// with any geometry createParticles knows (box, cylinder, sphere, half-space, closed STL, ...).
// After each step the water particles inside an outlet are removed; the mass each outlet took,
// in the step and in total, goes to the log, so that mass in, out and held can be balanced.
// Inlets, which feed water at a prescribed velocity or level, are in the same file (Inlets.H).

#include "geometry/Shape.H"
#include "particleSet/ParticleSet.H"

#include <filesystem>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace sphdem
{

template<int Dim>
class Outlets
{
public:
    // The outlets of <case>/constant/openBoundaries; empty if the file or its outlets are absent.
    static Outlets read(const std::filesystem::path& caseDir);

    bool empty() const { return zones_.empty(); }
    // Removes the water particles inside any outlet (a particle inside two counts for the first);
    // returns the number removed.
    std::size_t apply(ParticleSet<Dim>& water);

    double massOut() const;  // [kg; 2D kg/m] since the run started
    // "Outlets: downstream 12 particles, 0.108 kg (total 3.4 kg)" for the step just taken.
    void report(std::ostream& os) const;
    std::string summary() const;

private:
    struct Zone
    {
        std::string name;
        std::unique_ptr<Shape<Dim>> shape;
        std::size_t removedLast = 0;
        double massLast = 0, massTotal = 0;
    };
    std::vector<Zone> zones_;
};

extern template class Outlets<2>;
extern template class Outlets<3>;

}  // namespace sphdem
