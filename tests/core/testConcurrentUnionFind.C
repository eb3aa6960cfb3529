// Disjoint sets united on all threads against a serial flood fill: the same sets, each with its
// smallest member as root (the floating-cluster numbering of the pressure equation relies on it).

#include "parallel/ConcurrentUnionFind.H"

#include <gtest/gtest.h>

#include <random>
#include <utility>
#include <vector>

using namespace sphdem;

TEST(ConcurrentUnionFind, SetsAndRootsAreTheSerialFloodFills)
{
    // 20 000 nodes, 12 000 random edges: many sets of a few nodes and some large ones.
    const unsigned n = 20000;
    std::mt19937 rng(7);
    std::uniform_int_distribution<unsigned> node(0, n - 1);
    std::vector<std::pair<unsigned, unsigned>> edges(12000);
    for (auto& e : edges) e = {node(rng), node(rng)};

    ConcurrentUnionFind sets;
    sets.reset(n);
#pragma omp parallel for schedule(dynamic, 64)
    for (long k = 0; k < long(edges.size()); ++k) sets.unite(edges[std::size_t(k)].first, edges[std::size_t(k)].second);

    std::vector<std::vector<unsigned>> adjacent(n);
    for (const auto& [a, b] : edges) adjacent[a].push_back(b), adjacent[b].push_back(a);
    std::vector<long> smallest(n, -1);
    std::size_t nSets = 0, largest = 0;
    for (unsigned start = 0; start < n; ++start)
    {
        if (smallest[start] >= 0) continue;
        ++nSets;
        std::vector<unsigned> stack{start}, members;
        smallest[start] = start;
        while (!stack.empty())
        {
            const unsigned i = stack.back();
            stack.pop_back();
            members.push_back(i);
            for (unsigned j : adjacent[i])
                if (smallest[j] < 0) smallest[j] = start, stack.push_back(j);
        }
        largest = std::max(largest, members.size());
    }
    for (unsigned i = 0; i < n; ++i) ASSERT_EQ(sets.find(i), unsigned(smallest[i])) << "node " << i;
    EXPECT_GT(largest, 100u) << "the test must exercise sets that threads unite concurrently";
    EXPECT_GT(nSets, 1000u);
}
