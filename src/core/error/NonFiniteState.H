#pragma once
// The error a solver throws when its state stops being finite (a blow-up): besides the message,
// which particles of which set went bad, so that the program can write them for inspection
// (VTK/<set>_error.vtp) before it stops. Their positions are finite ones they had: water
// before the failed step, grains at the DEM's last neighbour-list build.

#include "FatalError.H"

#include <string>
#include <vector>

namespace sphdem
{

class NonFiniteState : public FatalError
{
public:
    NonFiniteState(const std::string& message, std::string set, std::vector<std::size_t> particles)
        : FatalError(message), set_(std::move(set)), particles_(std::move(particles))
    {
    }
    const std::string& set() const { return set_; }
    const std::vector<std::size_t>& particles() const { return particles_; }

private:
    std::string set_;
    std::vector<std::size_t> particles_;
};

}  // namespace sphdem
