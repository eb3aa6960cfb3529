#include "GhostLayer.H"
#include "neighbours/CellList.H"
#include "solver/GrainPairs.H"

#include <algorithm>

namespace sphdem
{

template<int Dim>
std::vector<std::size_t> ghostsPerSubdomain(const std::vector<Vector<Dim>>& x, const std::vector<int>& subdomain,
                                            int subdomains, double range)
{
    std::vector<std::size_t> ghosts(std::size_t(subdomains), 0);
    if (x.empty() || !(range > 0)) return ghosts;
    CellList<Dim> cells;
    cells.build(x, range, enclosingDomain(x, range));
    const double r2 = range * range;
    std::vector<int> receivers;  // the other subdomains particle i is a ghost of
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        receivers.clear();
        cells.forNeighbourCells(cells.cellCoordinates(x[i]), [&](long c) {
            for (unsigned k = cells.cellStart()[std::size_t(c)]; k < cells.cellStart()[std::size_t(c) + 1]; ++k)
            {
                const unsigned j = cells.particles()[k];
                if (subdomain[j] != subdomain[i] && (x[i] - x[j]).squaredNorm() < r2
                    && std::find(receivers.begin(), receivers.end(), subdomain[j]) == receivers.end())
                    receivers.push_back(subdomain[j]);
            }
        });
        for (int p : receivers) ++ghosts[std::size_t(p)];
    }
    return ghosts;
}

template std::vector<std::size_t> ghostsPerSubdomain<2>(const std::vector<Vector<2>>&, const std::vector<int>&, int, double);
template std::vector<std::size_t> ghostsPerSubdomain<3>(const std::vector<Vector<3>>&, const std::vector<int>&, int, double);

}  // namespace sphdem
