// Cell-list pair search against brute force: random 2D and 3D sets, with and without periodic
// directions, within one set and between two sets. Pair sets must be identical (no tolerance:
// a missed or extra pair is a bug).

#include "kernels/Kernels.H"
#include "neighbours/SupportPairs.H"
#include "particleSet/ParticleSet.H"

#include <gtest/gtest.h>

#include <random>
#include <set>

using namespace sphdem;

namespace
{

template<int Dim>
std::vector<Vector<Dim>> randomPoints(std::size_t n, const Domain<Dim>& domain, unsigned seed, double margin = 0)
{
    std::mt19937 rng(seed);
    std::vector<Vector<Dim>> x(n);
    for (auto& p : x)
        for (int k = 0; k < Dim; ++k)
        {
            // Non-periodic sets may stick out of the box: the search must clamp, not miss.
            const double lo = domain.lower[k] - (domain.periodic[k] ? 0 : margin);
            const double hi = domain.upper[k] + (domain.periodic[k] ? 0 : margin);
            p[k] = std::uniform_real_distribution<double>(lo, hi)(rng);
        }
    return x;
}

template<int Dim>
void checkAgainstBruteForce(const std::array<bool, Dim>& periodic, double radius, bool twoSets)
{
    Domain<Dim> domain;
    domain.lower.setConstant(-0.5);
    domain.upper.setConstant(1.0);
    domain.periodic = periodic;
    const std::size_t n = Dim == 2 ? 3000 : 4000;
    const auto query = randomPoints<Dim>(n, domain, 1, 0.2);
    const auto target = twoSets ? randomPoints<Dim>(n / 2, domain, 2, 0.2) : query;

    CellList<Dim> cells;
    cells.build(target, radius, domain);
    PairList pairs;
    buildPairList(query, target, cells, radius, !twoSets, pairs);

    std::size_t total = 0;
    for (std::size_t i = 0; i < query.size(); ++i)
    {
        std::set<unsigned> expected;
        for (std::size_t j = 0; j < target.size(); ++j)
        {
            if (!twoSets && i == j) continue;
            if (domain.displacement(query[i], target[j]).norm() < radius) expected.insert(unsigned(j));
        }
        const std::set<unsigned> found(pairs.neighbours.begin() + long(pairs.begin(i)),
                                       pairs.neighbours.begin() + long(pairs.end(i)));
        ASSERT_EQ(found.size(), pairs.end(i) - pairs.begin(i)) << "duplicate neighbour of " << i;
        ASSERT_EQ(found, expected) << "particle " << i;
        total += expected.size();
    }
    EXPECT_EQ(total, pairs.nPairs());
    EXPECT_GT(total, n) << "the test must exercise real neighbourhoods";
}

}  // namespace

TEST(NeighbourSearch, open2D) { checkAgainstBruteForce<2>({false, false}, 0.05, false); }
TEST(NeighbourSearch, open3D) { checkAgainstBruteForce<3>({false, false, false}, 0.12, false); }
TEST(NeighbourSearch, periodic2D) { checkAgainstBruteForce<2>({true, false}, 0.05, false); }
TEST(NeighbourSearch, periodic3D) { checkAgainstBruteForce<3>({true, true, false}, 0.12, false); }
TEST(NeighbourSearch, fullyPeriodic3D) { checkAgainstBruteForce<3>({true, true, true}, 0.12, false); }
// Periodic lengths of only two or three cells: neighbour cells alias and must be visited once.
TEST(NeighbourSearch, periodicFewCells2D) { checkAgainstBruteForce<2>({true, true}, 0.7, false); }
TEST(NeighbourSearch, betweenTwoSets2D) { checkAgainstBruteForce<2>({true, false}, 0.05, true); }
TEST(NeighbourSearch, betweenTwoSets3D) { checkAgainstBruteForce<3>({false, false, false}, 0.12, true); }

TEST(NeighbourSearch, periodicLengthBelowTwoRadiiIsRefused)
{
    Domain<2> domain;
    domain.periodic = {true, false};
    CellList<2> cells;
    EXPECT_THROW(cells.build({Vector2(0.5, 0.5)}, 0.6, domain), FatalError);
}

TEST(NeighbourSearch, cellOrderSortKeepsIdsWithTheirParticles)
{
    ParticleSet<3> set("water", ParticleKind::fluid);
    Domain<3> domain;
    set.append(2000);
    auto& speed = set.addField<scalar>("speed");
    const auto x = randomPoints<3>(set.size(), domain, 7);
    for (std::size_t i = 0; i < set.size(); ++i)
    {
        set.position()[i] = x[i];
        speed[i] = double(set.id()[i]) * 0.5;
    }
    CellList<3> cells;
    cells.build(set.position(), 0.1, domain);
    set.reorder(cells.cellOrder());
    // After sorting, cell indices are non-decreasing and every field moved with its particle.
    long previous = -1;
    std::set<label> ids;
    for (std::size_t i = 0; i < set.size(); ++i)
    {
        const long c = cells.cellOf(set.position()[i]);
        EXPECT_GE(c, previous);
        previous = c;
        EXPECT_EQ(set.field<scalar>("speed")[i], double(set.id()[i]) * 0.5);
        EXPECT_EQ(set.position()[i], x[std::size_t(set.id()[i])]);
        ids.insert(set.id()[i]);
    }
    EXPECT_EQ(ids.size(), set.size());
}

// The coupling reads the grains' water neighbours off the water's list of water and grains:
// turned round, that list must be exactly the grains' own search, pair for pair.
TEST(NeighbourSearch, transposedPairsAreTheReverseSearch)
{
    Domain<2> domain;
    domain.lower.setConstant(-0.5);
    domain.upper.setConstant(1.0);
    const auto water = randomPoints<2>(3000, domain, 3, 0.1);
    const auto grains = randomPoints<2>(1000, domain, 4, 0.2);  // some beyond the water
    const double radius = 0.06;
    std::vector<Vector<2>> all(water);
    all.insert(all.end(), grains.begin(), grains.end());
    CellList<2> allCells;
    allCells.build(all, radius, domain);  // points beyond the box are clamped into its edge cells
    PairList waterPairs, transposed;
    buildPairList(water, all, allCells, radius, true, waterPairs);
    transposePairs(waterPairs, water.size(), grains.size(), transposed);

    CellList<2> waterCells;
    waterCells.build(water, radius, domain);
    PairList direct;
    buildPairList(grains, water, waterCells, radius, false, direct);
    ASSERT_EQ(transposed.nParticles(), grains.size());
    ASSERT_EQ(transposed.nPairs(), direct.nPairs());
    EXPECT_GT(direct.nPairs(), grains.size()) << "the test must exercise real neighbourhoods";
    for (std::size_t g = 0; g < grains.size(); ++g)
    {
        std::vector<unsigned> a(transposed.neighbours.begin() + long(transposed.begin(g)), transposed.neighbours.begin() + long(transposed.end(g)));
        std::vector<unsigned> b(direct.neighbours.begin() + long(direct.begin(g)), direct.neighbours.begin() + long(direct.end(g)));
        EXPECT_TRUE(std::is_sorted(a.begin(), a.end())) << "grain " << g;
        std::sort(b.begin(), b.end());
        ASSERT_EQ(a, b) << "grain " << g;
    }
}

// ISPH searches once per step with a 10% skin, then keeps the pairs within the support at the
// predicted positions with their kernel values. After a move smaller than half the skin those
// must be exactly the pairs a search at the new positions finds, with W and dW/dr / r of the
// kernel (to round-off), each reported once to the caller with its |r|^2.
TEST(NeighbourSearch, supportPairsAreTheSearchAtTheMovedPositions)
{
    Domain<3> domain;
    domain.lower.setConstant(0);
    domain.upper.setConstant(1);
    domain.periodic = {true, false, false};
    const double support = 0.1, skin = 0.1 * support;
    const WendlandC2<3> kernel(support / WendlandC2<3>::supportRatio);
    const auto x = randomPoints<3>(4000, domain, 5);
    std::mt19937 rng(6);
    std::uniform_real_distribution<double> step(-0.25 * skin / std::sqrt(3.0), 0.25 * skin / std::sqrt(3.0));
    std::vector<Vector<3>> moved(x);
    for (auto& p : moved)
    {
        for (int k = 0; k < 3; ++k) p[k] += step(rng);
        domain.wrap(p);
    }
    CellList<3> cells;
    cells.build(x, support + skin, domain);
    PairList candidates;
    buildPairList(x, x, cells, support + skin, true, candidates);
    SupportPairs<3> pairs;
    std::vector<double> reportedW(x.size(), 0.0), reportedGradR2(x.size(), 0.0);
    std::vector<int> reports(x.size(), 0);
    buildSupportPairs(candidates, moved, domain, kernel, support, pairs, [&](std::size_t i, unsigned, const PairGeometry& g) {
        reportedW[i] += g.W;
        reportedGradR2[i] += g.gradFactor * g.r2;
        ++reports[i];
    });

    std::size_t total = 0;
    ASSERT_EQ(pairs.nParticles(), x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        std::set<unsigned> expected;
        for (std::size_t j = 0; j < x.size(); ++j)
            if (j != i && domain.displacement(moved[i], moved[j]).norm() < support) expected.insert(unsigned(j));
        std::set<unsigned> found;
        double sumW = 0, sumGradR2 = 0;
        for (std::size_t q = pairs.begin(i); q < pairs.end(i); ++q)
        {
            const unsigned j = pairs.neighbours[q];
            found.insert(j);
            const double r = domain.displacement(moved[i], moved[j]).norm();
            EXPECT_NEAR(pairs.W[q], kernel.W(r), 1e-12 * kernel.W(0));
            EXPECT_NEAR(pairs.gradFactor[q], kernel.dWdr(r) / r, 1e-9 * std::abs(kernel.dWdr(0.5 * support) / (0.5 * support)));
            sumW += pairs.W[q];
            sumGradR2 += pairs.gradFactor[q] * domain.displacement(moved[i], moved[j]).squaredNorm();
        }
        ASSERT_EQ(found, expected) << "particle " << i;
        EXPECT_EQ(std::size_t(reports[i]), pairs.end(i) - pairs.begin(i));
        EXPECT_DOUBLE_EQ(reportedW[i], sumW);
        // the reported |r|^2 is the pair's at the moved positions, bit for bit (the free surface's
        // missing support is summed from it and must equal a sweep's over the kept pairs)
        EXPECT_EQ(reportedGradR2[i], sumGradR2);
        total += expected.size();
    }
    EXPECT_GT(total, 10 * x.size()) << "the test must exercise real neighbourhoods";
}
