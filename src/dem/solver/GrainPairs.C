#include "GrainPairs.H"

#include <algorithm>
#include <numeric>

namespace sphdem
{

template<int Dim>
Domain<Dim> enclosingDomain(const std::vector<Vector<Dim>>& x, double margin)
{
    Domain<Dim> box;
    box.lower = Vector<Dim>::Constant(1e300);
    box.upper = Vector<Dim>::Constant(-1e300);
    for (const auto& p : x) box.lower = box.lower.cwiseMin(p), box.upper = box.upper.cwiseMax(p);
    box.upper.array() += margin;
    return box;
}

template<int Dim>
std::uint64_t GrainPairs<Dim>::key(label a, label b)
{
    if (a > b) std::swap(a, b);
    return (std::uint64_t(a) << 32) | std::uint64_t(b);
}

template<int Dim>
typename GrainPairs<Dim>::Saved GrainPairs<Dim>::save(const std::vector<label>& ids, std::size_t below) const
{
    std::vector<std::size_t> active;
    for (std::size_t c = 0; c < size(); ++c)
        if (spring[c].squaredNorm() > 0 && std::min(first[c], second[c]) < below) active.push_back(c);
    std::vector<std::uint64_t> k(active.size());
    for (std::size_t a = 0; a < active.size(); ++a) k[a] = key(ids[first[active[a]]], ids[second[active[a]]]);
    std::vector<std::size_t> order(active.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return k[a] < k[b]; });
    Saved s;
    for (std::size_t o : order)
    {
        const std::size_t c = active[o];
        s.keys.push_back(k[o]);
        s.springs.push_back(ids[first[c]] < ids[second[c]] ? spring[c] : Vector<Dim>(-spring[c]));
    }
    return s;
}

template<int Dim>
void GrainPairs<Dim>::restore(const Saved& saved, const std::vector<label>& ids)
{
    // The saved keys are sorted by lower id, then higher: where the ids are dense (the usual
    // case: they are numbered from 0 and few grains leave) an offset per lower id narrows a
    // pair's search to that grain's few saved pairs. A search through all of them cost as much
    // as building the list (the 2D granular collapse rebuilds every few sub-steps).
    const std::uint64_t lowest = saved.keys.empty() ? 0 : saved.keys.front() >> 32,
                        highest = saved.keys.empty() ? 0 : saved.keys.back() >> 32;
    const bool dense = highest - lowest < 4 * saved.keys.size() + 1024;
    std::vector<std::size_t> byLowerId(dense ? highest - lowest + 2 : 0, 0);
    for (std::size_t s = 0; dense && s < saved.keys.size(); ++s) ++byLowerId[(saved.keys[s] >> 32) - lowest + 1];
    std::partial_sum(byLowerId.begin(), byLowerId.end(), byLowerId.begin());
    const auto range = [&](std::uint64_t k) -> std::pair<std::size_t, std::size_t>
    {
        if (!dense) return {0, saved.keys.size()};
        const std::uint64_t a = k >> 32;
        if (a < lowest || a > highest) return {0, 0};
        return {byLowerId[a - lowest], byLowerId[a - lowest + 1]};
    };
    // Parallel only for large lists: a rebuild happens every few sub-steps (see DemSolver::parallel).
    #pragma omp parallel for schedule(static) if (size() > 16384)
    for (std::size_t c = 0; c < size(); ++c)
    {
        const std::uint64_t k = key(ids[first[c]], ids[second[c]]);
        const auto [from, to] = range(k);
        const auto it = std::lower_bound(saved.keys.begin() + long(from), saved.keys.begin() + long(to), k);
        const bool found = it != saved.keys.begin() + long(to) && *it == k;
        const Vector<Dim> fromLowerId = found ? saved.springs[std::size_t(it - saved.keys.begin())] : Vector<Dim>::Zero();
        spring[c] = ids[first[c]] < ids[second[c]] ? fromLowerId : Vector<Dim>(-fromLowerId);
    }
}

template<int Dim>
void GrainPairs<Dim>::rebuild(const std::vector<Vector<Dim>>& x, const std::vector<double>& r,
                              double skin, const std::vector<label>* ids, std::size_t owned)
{
    const std::size_t n = x.size();
    first.clear();
    second.clear();
    if (n > 0)
    {
        const double radius = 2 * *std::max_element(r.begin(), r.end()) + skin;
        const Domain<Dim> box = enclosingDomain(x, radius);
        cells_.build(x, radius, box);
        buildPairList(x, x, cells_, radius, true, pairs_);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t k = pairs_.begin(i); k < pairs_.end(i); ++k)
            {
                const unsigned j = pairs_.neighbours[k];
                if (j <= i || i >= owned) continue;  // (j > i >= owned: two ghosts)
                const double reach = r[i] + r[j] + skin;
                if ((x[i] - x[j]).squaredNorm() < reach * reach)
                {
                    const bool swap = ids && (*ids)[j] < (*ids)[i];
                    first.push_back(swap ? j : unsigned(i));
                    second.push_back(swap ? unsigned(i) : j);
                }
            }
    }
    const std::size_t m = first.size();
    spring.assign(m, Vector<Dim>::Zero());
    force.assign(m, Vector<Dim>::Zero());
    torqueFirst.assign(m, zeroSpin<Dim>());
    torqueSecond.assign(m, zeroSpin<Dim>());
    touching.assign(m, 0);
    start.assign(n + 1, 0);
    for (std::size_t c = 0; c < m; ++c) ++start[first[c] + 1], ++start[second[c] + 1];
    for (std::size_t g = 0; g < n; ++g) start[g + 1] += start[g];
    entries.resize(2 * m);
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t c = 0; c < m; ++c)
    {
        entries[fill[first[c]]++] = 2 * c;
        entries[fill[second[c]]++] = 2 * c + 1;
    }
    if (ids) sortEntriesByPartnerId(*ids);
}

template<int Dim>
void GrainPairs<Dim>::sortEntriesByPartnerId(const std::vector<label>& ids)
{
    // A grain's force is the sum of its pair forces in the order of its entries. In the order of
    // the partners' ids it is the same sum, to the bit, whatever the grains' indices: after a sort
    // by cell, a restart or a decomposition into subdomains, and in a serial run.
    const auto partnerId = [&](std::size_t e) { return ids[e % 2 == 0 ? second[e / 2] : first[e / 2]]; };
    const std::size_t n = start.size() - 1;
    #pragma omp parallel for schedule(static) if (n > 16384)
    for (std::size_t g = 0; g < n; ++g)
    {
        const auto begin = entries.begin() + long(start[g]), end = entries.begin() + long(start[g + 1]);
        if (end - begin < 2) continue;
        // (a grain has a few tens of pairs, a large one among small ones a few hundred: an insertion sort)
        for (auto k = begin + 1; k < end; ++k)
            for (auto j = k; j > begin && partnerId(*(j - 1)) > partnerId(*j); --j) std::iter_swap(j - 1, j);
    }
}

template Domain<2> enclosingDomain<2>(const std::vector<Vector<2>>&, double);
template Domain<3> enclosingDomain<3>(const std::vector<Vector<3>>&, double);
template struct GrainPairs<2>;
template struct GrainPairs<3>;

}  // namespace sphdem
