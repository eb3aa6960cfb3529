#pragma once
// The volume of a grain, a sphere of diameter d also in 2D (there in a slab one diameter thick):
// the sphere's volume for its mass, buoyancy and drag; per unit depth for the 2D porosity.

#include <cmath>

namespace sphdem
{

inline double sphereVolume(double d) { return M_PI / 6 * d * d * d; }

// Solid volume a grain puts into the water's space: the sphere in 3D; in 2D the slab sphere's
// per unit depth, pi d^2/6 = (2/3) pi R^2 (not the disc's pi d^2/4: a disc bed would leave a
// porosity of about 0.1).
template<int Dim>
double solidVolume(double d)
{
    return Dim == 3 ? sphereVolume(d) : M_PI / 6 * d * d;
}

}  // namespace sphdem
