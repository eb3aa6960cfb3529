#pragma once
// A rigid wall the grains collide with: planes, boxes and triangulated surfaces (STL), chosen by
// "type" in constant/demProperties walls { <name> { type ...; } }. A wall may translate with a
// prescribed velocity during a time window (a gate that lifts):
//     motion { velocity (0 0.5 0); startTime 0; endTime 0.2; }
// Each wall finds its contacts with all grains in one call (one virtual call per wall and step,
// none per grain); the force law is applied by the DEM solver.

#include "dictionary/Dictionary.H"
#include "primitives/Vector.H"
#include "runTimeSelection/RunTimeSelection.H"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace sphdem
{

template<int Dim>
struct WallContact
{
    unsigned grain;        // index in the grain set
    long feature;          // which face, edge or vertex of the wall (keys the tangential history)
    Vector<Dim> normal;    // unit, from the grain centre towards the wall
    double overlap;        // > 0 in contact
};

template<int Dim>
class Wall
{
public:
    Wall(std::string name, const Dictionary& dict);
    virtual ~Wall() = default;

    // Builds the wall of dict's "type"; STL files are looked up in <case>/constant/triSurface.
    static std::unique_ptr<Wall> New(const std::string& name, const Dictionary& dict,
                                     const std::filesystem::path& caseDir);
    static std::vector<std::string> typeNames();
    // Each wall type adds itself in its own file.
    using Table = RunTimeSelectionTable<Wall, const std::string& /*name*/, const Dictionary&,
                                        const std::filesystem::path& /*caseDir*/>;
    // The factory of a wall type that has no use for the case directory.
    template<class Model>
    static std::unique_ptr<Wall> constructWithoutCase(const std::string& name, const Dictionary& dict,
                                                      const std::filesystem::path&)
    {
        return std::make_unique<Model>(name, dict);
    }

    const std::string& name() const { return name_; }
    virtual std::string describe() const = 0;

    // Appends every contact of the grains (centres x, radii r) with the wall at time t whose
    // overlap exceeds -margin (slightly apart ones are contacts that may have ended in the step).
    void collect(const std::vector<Vector<Dim>>& x, const std::vector<double>& r, double t, double margin,
                 std::vector<WallContact<Dim>>& out) const;

    // Prescribed translation.
    Vector<Dim> velocity(double t) const;
    Vector<Dim> displacement(double t) const;

    // The wall's own grainWall { } entries, overriding the global ones (may be null).
    const Dictionary* interaction() const { return interaction_; }

protected:
    // As collect, with positions in the wall's frame at rest (x - displacement).
    virtual void collectAtRest(const std::vector<Vector<Dim>>& x, const std::vector<double>& r, const Vector<Dim>& shift,
                               double margin, std::vector<WallContact<Dim>>& out) const = 0;

private:
    std::string name_;
    Vector<Dim> velocity_ = Vector<Dim>::Zero();
    double startTime_ = 0, endTime_ = 1e300;
    const Dictionary* interaction_ = nullptr;
};

extern template class Wall<2>;
extern template class Wall<3>;
extern template class RunTimeSelectionTable<Wall<2>, const std::string&, const Dictionary&, const std::filesystem::path&>;
extern template class RunTimeSelectionTable<Wall<3>, const std::string&, const Dictionary&, const std::filesystem::path&>;

}  // namespace sphdem
