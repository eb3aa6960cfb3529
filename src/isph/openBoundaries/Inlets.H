#pragma once
// Inlet buffers: water fed into the case at a prescribed velocity or level, so that an overflow
// can run as long as the experiment. constant/openBoundaries (optional):
//     inlets
//     {
//         sea
//         {
//             type      level;                        // level | velocity
//             buffer    { min (-0.04 0); max (0 0.5); } // a box outside the flow, on the water's lattice
//             direction (1 0);                        // the way the water enters: an axis
//             level     0.3;                          // [m] the water level in the buffer (height along -g)
//             velocity  0.5;                          // [m/s] type velocity only
//         }
//     }
// The buffer holds layers of water particles on the lattice of the case's spacing, filled up to
// the level. They move as one lattice along `direction` with the inflow velocity and hold the
// hydrostatic pressure rho g (level - height): the solver takes both as given (ImposedWater), so
// the water beside the inlet plane (the buffer's face along `direction`) sees a full kernel
// support carrying the inflow. A particle that crosses the plane joins the flow (mass in); when
// the rearmost layer has moved a spacing, a new one enters at the back.
//  - velocity: the buffer moves at `velocity`; the discharge is velocity x the depth below the level.
//  - level: the buffer moves with the mean normal velocity of the water just inside the plane
//    (within the kernel support, below the level), never backwards: a reservoir at a constant
//    level that gives what the flow draws. It needs water against the plane to draw it.
// Water of the flow that comes back into a buffer is removed and counted as returned.
// The particles' field `inlet` holds the index + 1 of their buffer (0 in the flow), so a restart
// carries its buffers on.

#include "particleSet/ParticleSet.H"
#include "projection/IsphSolver.H"

#include <algorithm>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace sphdem
{

template<int Dim>
class Inlets
{
public:
    enum class Type { velocity, level };

    // The inlets of <case>/constant/openBoundaries (empty if the file or its inlets are absent),
    // for water of density rho at lattice spacing dx with kernel support R under gravity g.
    static Inlets read(const std::filesystem::path& caseDir, double dx, double R, double rho, const Vector<Dim>& gravity);

    bool empty() const { return zones_.empty(); }

    // Between steps: particles past an inlet plane join the flow, returned water is removed, the
    // buffers get their new layers (the first call fills them, replacing any water inside), and
    // imposed() is set for the water as it then is.
    void feed(ParticleSet<Dim>& water);
    // The buffers' velocity and pressure, indexed like the water after the last feed.
    const ImposedWater<Dim>& imposed() const { return imposed_; }

    double massIn() const;        // [kg; 2D kg/m] since the run started, net of the returned water
    // "Inlets: sea 12 particles, 0.108 kg (total 3.4 kg) at 0.21 m/s" for the last feed.
    void report(std::ostream& os) const;
    std::string summary() const;

private:
    struct Zone
    {
        std::string name;
        Type type = Type::velocity;
        Vector<Dim> lower, upper;   // the buffer box
        int axis = 0;               // direction = sign e_axis
        double sign = 1;
        double plane = 0;           // the inlet plane's coordinate on that axis
        double depth = 0;           // the buffer's extent behind the plane
        double level = 0, speed = 0;
        std::vector<Vector<Dim>> crossSection;  // one layer's lattice points, on the plane
        // what the last feed did
        double velocity = 0;
        std::size_t enteredLast = 0, returnedLast = 0;
        double massLast = 0, massReturnedLast = 0, massTotal = 0;
    };

    Vector<Dim> normal(const Zone& z) const;
    double highestCorner(const Zone& z) const;  // the height of the buffer box's highest corner
    void fillCrossSection(Zone& z) const;       // one layer's lattice (read)
    double behindPlane(const Zone& z, const Vector<Dim>& x) const { return z.sign * (x[z.axis] - z.plane); }
    bool inBuffer(const Zone& z, const Vector<Dim>& x) const;
    double height(const Vector<Dim>& x) const;
    // rho |g| (level - height): the buffer's pressure at x (0 above the level).
    double hydrostaticPressure(const Zone& z, const Vector<Dim>& x) const
    {
        return rho_ * gravity_.norm() * std::max(0.0, z.level - height(x));
    }
    double inflowVelocity(const Zone& z, const ParticleSet<Dim>& water) const;
    void addLayer(ParticleSet<Dim>& water, std::size_t zone, double s);
    // The steps of feed: buffer water past its plane joins the flow and the flow's water in a
    // buffer leaves; new layers behind the rearmost; the buffers' imposed velocity and pressure.
    void releaseAndTakeBack(ParticleSet<Dim>& water);
    void addLayers(ParticleSet<Dim>& water);
    void imposeBuffers(const ParticleSet<Dim>& water);

    std::vector<Zone> zones_;
    double dx_ = 0, R_ = 0, rho_ = 0;
    Vector<Dim> gravity_ = Vector<Dim>::Zero();
    bool filled_ = false;
    ImposedWater<Dim> imposed_;
};

extern template class Inlets<2>;
extern template class Inlets<3>;

}  // namespace sphdem
