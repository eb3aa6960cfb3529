#pragma once
// constant/demProperties: the contact laws, the grain-grain and grain-wall properties, the walls,
// the time-step rule and the bounds the grains must stay in. Every entry is documented in
// doc/dem.md; misspelt keywords are warned about with the closest valid one.

#include "contact/ContactModel.H"
#include "dictionary/Dictionary.H"

#include <filesystem>
#include <optional>

namespace sphdem
{

enum class LostGrainAction { stop, remove };

template<int Dim>
struct DemSettings
{
    Dictionary dict;                    // the whole file (walls and interactions are read from it)
    ContactModel model;
    double stepsPerCollision = 50;      // N in deltaT = t_c / N
    double fixedDeltaT = 0;             // > 0: the user's DEM step (checked against t_c / 10)
    double neighbourSkin = 0.1;         // Verlet skin, fraction of the largest diameter
    bool rotation = true;               // false: grains translate only
    double inertiaFactor = 0.4;         // I / (m R^2): 2/5 sphere (3D, and 2D slab spheres), 1/2 disk
    double characteristicVelocity = 1;  // [m/s] impact speed for the Hertz contact time
    bool bounded = false;
    Vector<Dim> boundsMin, boundsMax;
    LostGrainAction onExit = LostGrainAction::stop;

    // A grain's moment of inertia about its centre [kg m^2].
    double momentOfInertia(double mass, double diameter) const { return inertiaFactor * mass * diameter * diameter / 4; }

    static DemSettings parse(Dictionary dict);
    static DemSettings read(const std::filesystem::path& caseDir);
};

extern template struct DemSettings<2>;
extern template struct DemSettings<3>;

}  // namespace sphdem
