#pragma once
// The ghosts of a decomposition: the particles within `range` of a particle of another
// subdomain, which that subdomain must receive to compute its own particles' interactions.
// decomposePar reports their number per subdomain (as OpenFOAM reports processor faces): the
// cost of the seams, and how much a method's cut saves.

#include "primitives/Vector.H"

#include <vector>

namespace sphdem
{

// Subdomain p's ghosts: the particles of other subdomains within `range` of one of p's.
template<int Dim>
std::vector<std::size_t> ghostsPerSubdomain(const std::vector<Vector<Dim>>& x, const std::vector<int>& subdomain,
                                            int subdomains, double range);

extern template std::vector<std::size_t> ghostsPerSubdomain<2>(const std::vector<Vector<2>>&, const std::vector<int>&, int, double);
extern template std::vector<std::size_t> ghostsPerSubdomain<3>(const std::vector<Vector<3>>&, const std::vector<int>&, int, double);

}  // namespace sphdem
