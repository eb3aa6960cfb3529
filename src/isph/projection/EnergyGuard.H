#pragma once
// Stops a run of water alone (no grains, no inlets) whose mechanical energy climbs. Gravity,
// walls, viscosity, porous resistance and outlets can only take energy away, so energy that rises
// well above the lowest it had, and keeps setting new highs, is a blow-up on its way. It is caught
// before the speeds become absurd and before they are written: a dry bed of porosity 0.1
// (d = 0.2 mm) under a falling column climbed 3% above its lowest within 20 steps, and set a
// second high 2 steps later, while its fastest particle went from 5 to 10 m/s; unguarded it
// reached 93 m/s 0.05 s later.
// What it lets pass: an impact's one-step overshoot (a column thrown flat at a wall doubles its
// energy for one step, then loses it), and a jump that then decays (the jet a 10 m/s impact
// throws up the wall: +15% in one step), which the stability suite bounds by speed instead.

#include "error/FatalError.H"

#include <limits>
#include <sstream>
#include <string>

namespace sphdem
{

class EnergyGuard
{
public:
    // `scale`: the energy the water could release at the start (kinetic, plus potential above its
    // lowest point). The run stops when the energy stands more than `tolerance` of it above the
    // lowest so far and has set `highs` new highs there.
    EnergyGuard(double energy, double scale, double tolerance = 0.03, int highs = 2)
        : lowest_(energy), scale_(scale), tolerance_(tolerance), highsToStop_(highs)
    {}

    // Throws FatalError when the energy climbs; `where()` (called only then) says where the
    // fastest water is.
    template<class Where>
    void check(double energy, double time, const Where& where)
    {
        if (energy < lowest_) lowest_ = energy, lowestTime_ = time;
        if (scale_ <= 0 || energy - lowest_ <= tolerance_ * scale_)
        {
            highs_ = 0, highest_ = -std::numeric_limits<double>::max();
            return;
        }
        if (energy > highest_) highest_ = energy, ++highs_;
        if (highs_ < highsToStop_) return;
        std::ostringstream os;
        os << "the water's mechanical energy rose by " << energy - lowest_ << " J since t = " << lowestTime_ << " s ("
           << 100 * (energy - lowest_) / scale_ << "% of the " << scale_ << " J it could release at the start) and is still "
           << "climbing at t = " << time << " s: the flow is unstable (" << where() << ")";
        throw FatalError(os.str());
    }

private:
    double lowest_, lowestTime_ = 0, scale_, tolerance_;
    int highsToStop_, highs_ = 0;
    double highest_ = -std::numeric_limits<double>::max();
};

}  // namespace sphdem
