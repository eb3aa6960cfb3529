#include "WallContactHistory.H"

#include <algorithm>

namespace sphdem
{

template<int Dim>
void WallContactHistory<Dim>::lookup(const std::vector<Key>& now, std::vector<Vector<Dim>>& out) const
{
    out.assign(now.size(), Vector<Dim>::Zero());
    // Both lists are sorted: one walk through the stored keys (a search per contact cost as much
    // as the wall contacts' forces).
    auto it = keys.begin();
    for (std::size_t c = 0; c < now.size(); ++c)
    {
        while (it != keys.end() && *it < now[c]) ++it;
        if (it != keys.end() && *it == now[c])
        {
            out[c] = springs[it - keys.begin()];
            continue;
        }
        // A new feature of the same wall: inherit from a stored contact of that grain and wall
        // whose feature is not touched any more.
        const label grain = std::get<0>(now[c]);
        const int wall = std::get<1>(now[c]);
        for (auto o = std::lower_bound(keys.begin(), keys.end(), Key{grain, wall, -1});
             o != keys.end() && std::get<0>(*o) == grain && std::get<1>(*o) == wall; ++o)
            if (!std::binary_search(now.begin(), now.end(), *o))
            {
                out[c] = springs[o - keys.begin()];
                break;
            }
    }
}

template<int Dim>
void WallContactHistory<Dim>::store(const std::vector<Key>& now, const std::vector<Vector<Dim>>& nowSprings)
{
    keys.assign(now.begin(), now.end());
    springs.assign(nowSprings.begin(), nowSprings.end());
}

template struct WallContactHistory<2>;
template struct WallContactHistory<3>;

}  // namespace sphdem
