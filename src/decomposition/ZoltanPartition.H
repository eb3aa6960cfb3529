#pragma once
// Zoltan's geometric partition of weighted points into the subdomains of a DecompositionSettings,
// computed on one process (decomposePar). The same call on the ranks of a run repartitions them.

#include "DecompositionSettings.H"
#include "primitives/Vector.H"

#include <vector>

namespace sphdem
{

// The subdomain (0 .. settings.subdomains-1) of each point. Deterministic: the same points and
// weights give the same parts. FatalError if Zoltan fails.
template<int Dim>
std::vector<int> partitionPoints(const std::vector<Vector<Dim>>& points, const std::vector<double>& weights,
                                 const DecompositionSettings& settings);

extern template std::vector<int> partitionPoints<2>(const std::vector<Vector<2>>&, const std::vector<double>&, const DecompositionSettings&);
extern template std::vector<int> partitionPoints<3>(const std::vector<Vector<3>>&, const std::vector<double>&, const DecompositionSettings&);

}  // namespace sphdem
