// The tangential spring of a grain pair is the slip of the pair's first grain against its second:
// carried across a rebuild that reorders the grains (the sort by cell every 25 steps, a
// decomposition), it must change sign when the pair comes out the other way round.

#include "solver/GrainPairs.H"

#include <gtest/gtest.h>

using namespace sphdem;

TEST(GrainPairs, aSpringKeepsItsDirectionWhenAReorderingSwapsThePair)
{
    const std::vector<double> r{0.001, 0.001};
    const std::vector<label> ids{5, 9};
    GrainPairs<2> pairs;
    pairs.rebuild({Vector<2>(0, 0), Vector<2>(0.0019, 0)}, r, 1e-4);
    ASSERT_EQ(pairs.size(), 1u);
    pairs.spring[0] = Vector<2>(0, 1e-6);  // grain 5 has slipped up against grain 9
    const auto saved = pairs.save(ids);

    // The same pair with the grains swapped in memory: now grain 9 is first.
    pairs.rebuild({Vector<2>(0.0019, 0), Vector<2>(0, 0)}, r, 1e-4);
    pairs.restore(saved, {9, 5});
    ASSERT_EQ(pairs.size(), 1u);
    EXPECT_EQ(pairs.spring[0], Vector<2>(0, -1e-6)) << "grain 9 has slipped down against grain 5";

    // And back: the original orientation returns exactly.
    const auto again = pairs.save({9, 5});
    pairs.rebuild({Vector<2>(0, 0), Vector<2>(0.0019, 0)}, r, 1e-4);
    pairs.restore(again, ids);
    EXPECT_EQ(pairs.spring[0], Vector<2>(0, 1e-6));
}
