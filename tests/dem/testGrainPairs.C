// The tangential spring of a grain pair is the slip of the pair's first grain against its second:
// carried across a rebuild that reorders the grains (the sort by cell every 25 steps, a
// decomposition), it must change sign when the pair comes out the other way round. The contact
// history file keeps it by ids, of the lower id against the higher.

#include "solver/ContactHistoryFile.H"
#include "solver/GrainPairs.H"
#include "testHelpers.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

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

// A contactHistory written before its `pairSprings` entry holds each pair's spring of the grain
// first in memory, i.e. in the set's written order: read with that order, a pair whose higher id
// came first is turned, the others kept.
TEST(ContactHistoryFile, anOlderFileIsTurnedByTheWrittenOrder)
{
    const auto dir = test::scratchDirectory("contactHistoryOlder");
    std::ofstream(dir / "contactHistory") << "grainPairs (3 7 1 2); grainPairSprings ((1e-6 0) (0 2e-6));\n"
                                             "wallContacts (); wallContactSprings ();\n";
    auto h = ContactHistoryFile<2>::read(dir / "contactHistory");
    EXPECT_FALSE(h.lowerIdFirst);
    h.orientByIds({7, 1, 2, 3});  // 7 was before 3 in memory, 1 before 2
    EXPECT_EQ(h.grainPairSprings[0], Vector<2>(-1e-6, 0));
    EXPECT_EQ(h.grainPairSprings[1], Vector<2>(0, 2e-6));
    h.write(dir / "contactHistory");
    const auto again = ContactHistoryFile<2>::read(dir / "contactHistory");
    EXPECT_TRUE(again.lowerIdFirst);
    EXPECT_EQ(again.grainPairSprings, h.grainPairSprings);
}

// Ids that GrainPairs could not look up in the file's order are refused, naming the entry.
TEST(ContactHistoryFile, damagedIdsAreRefused)
{
    const auto dir = test::scratchDirectory("contactHistoryDamaged");
    for (const std::string pairs : {"(9 5)", "(-1 5)", "(1 2 1 2)"})
    {
        std::ofstream(dir / "contactHistory") << "pairSprings lowerIdFirst; grainPairs " << pairs << "; grainPairSprings ("
                                              << (pairs.size() > 6 ? "(0 0) (0 0)" : "(0 0)") << ");\n"
                                              << "wallContacts (); wallContactSprings ();\n";
        const std::string e = test::errorOf([&] { ContactHistoryFile<2>::read(dir / "contactHistory"); });
        EXPECT_NE(e.find("grainPairs"), std::string::npos) << pairs << ": " << e;
        EXPECT_NE(e.find("contactHistory"), std::string::npos) << e;
    }
}

// Across processes a seam pair is evaluated on both of its processes, whose memory orders differ:
// with ids the pair's first grain is the lower id on both, so both compute the same bits, and
// save() leaves out the pairs of two ghosts (indices at or above the process's own grains).
TEST(GrainPairs, pairsByIdPutTheLowerIdFirstAndSaveOnlyThoseWithAnOwnGrain)
{
    const std::vector<double> r(3, 0.001);
    const std::vector<label> ids{9, 5, 7};
    const std::vector<Vector<2>> x{Vector<2>(0, 0), Vector<2>(0.0019, 0), Vector<2>(0.0038, 0)};
    GrainPairs<2> pairs;
    pairs.rebuild(x, r, 1e-4, &ids);
    ASSERT_EQ(pairs.size(), 2u);  // 9-5 and 5-7 (9 and 7 are too far apart)
    for (std::size_t c = 0; c < pairs.size(); ++c) EXPECT_LT(ids[pairs.first[c]], ids[pairs.second[c]]);
    // Each grain's list still names every pair it is in, with its side.
    EXPECT_EQ(pairs.start[2] - pairs.start[1], 2u) << "grain 5 is in both pairs";
    pairs.spring.assign(2, Vector<2>(0, 1e-6));
    EXPECT_EQ(pairs.save(ids).keys.size(), 2u);
    // Grain 9 alone is this process's: the ghost pair 5-7 is not saved.
    const auto own = pairs.save(ids, 1);
    ASSERT_EQ(own.keys.size(), 1u);
    EXPECT_EQ(own.keys[0], GrainPairs<2>::key(5, 9));
    EXPECT_EQ(own.springs[0], Vector<2>(0, 1e-6)) << "first is grain 5, the lower id: its spring as saved";
    // Built for a process that owns grain 9 alone, the two ghosts' pair is not listed at all.
    pairs.rebuild(x, r, 1e-4, &ids, 1);
    ASSERT_EQ(pairs.size(), 1u);
    EXPECT_EQ(GrainPairs<2>::key(ids[pairs.first[0]], ids[pairs.second[0]]), GrainPairs<2>::key(5, 9));
}

// A grain's force is the sum over its entries in their order; in the order of the partners' ids
// it is the same sum, to the bit, however the grains are indexed (a sort by cell, a restart, the
// subdomains of a run across processes). A row of grains whose ids run against their positions,
// so that the cell search meets the partners in another order than their ids.
TEST(GrainPairs, eachGrainListsItsPairsInTheOrderOfItsPartnersIds)
{
    const int n = 12;
    std::vector<Vector<2>> x;
    std::vector<label> ids;
    for (int i = 0; i < n; ++i)
    {
        x.emplace_back(0.0009 * (i % 4), 0.0009 * (i / 4));  // a 4 x 3 block, each grain touching up to 8
        ids.push_back(label((7 * i + 5) % n));  // a permutation of 0 .. 11
    }
    const std::vector<double> r(n, 0.0006);
    GrainPairs<2> pairs;
    pairs.rebuild(x, r, 1e-4, &ids);
    std::size_t listed = 0;
    for (int g = 0; g < n; ++g)
    {
        std::vector<label> partners;
        for (std::size_t k = pairs.start[g]; k < pairs.start[g + 1]; ++k)
        {
            const std::size_t c = pairs.entries[k] / 2;
            partners.push_back(ids[pairs.entries[k] % 2 == 0 ? pairs.second[c] : pairs.first[c]]);
        }
        EXPECT_TRUE(std::is_sorted(partners.begin(), partners.end())) << "grain id " << ids[g];
        listed += partners.size();
    }
    EXPECT_EQ(listed, 2 * pairs.size());
    EXPECT_GE(pairs.size(), 20u) << "the block's neighbours, diagonals included, are listed";
}

// A rebuild finds each pair's saved spring by its ids: through an offset per lower id when the ids
// are dense, through a search of all saved pairs when they are spread (grains removed, or ids
// given by hand). A block of touching grains, each pair given its own spring, shuffled in memory
// and rebuilt: every pair gets its spring back, in both cases, and a pair new to the list none.
TEST(GrainPairs, aRebuildRestoresEverySpringWithDenseAndSpreadIds)
{
    for (const label stride : {label(1), label(1000000)})
    {
        const int n = 30;
        std::vector<Vector<2>> x;
        std::vector<label> ids;
        for (int i = 0; i < n; ++i)
        {
            x.emplace_back(0.0019 * (i % 6), 0.0019 * (i / 6));
            ids.push_back(label(i) * stride);
        }
        const std::vector<double> r(n, 0.001);
        GrainPairs<2> pairs;
        pairs.rebuild(x, r, 1e-4, &ids);
        const auto springOf = [&](label a, label b) { return Vector<2>(1e-9 * double(a / stride), 1e-9 * double(b / stride)); };
        for (std::size_t c = 0; c + 1 < pairs.size(); ++c)  // (the last pair is left without a spring)
            pairs.spring[c] = springOf(ids[pairs.first[c]], ids[pairs.second[c]]);
        const auto saved = pairs.save(ids);
        ASSERT_EQ(saved.keys.size(), pairs.size() - 1);

        std::vector<std::size_t> order(n);
        for (int i = 0; i < n; ++i) order[std::size_t(i)] = std::size_t((7 * i + 3) % n);
        std::vector<Vector<2>> shuffled;
        std::vector<label> shuffledIds;
        for (std::size_t o : order) shuffled.push_back(x[o]), shuffledIds.push_back(ids[o]);
        const label lastA = ids[pairs.first.back()], lastB = ids[pairs.second.back()];
        pairs.rebuild(shuffled, r, 1e-4, &shuffledIds);
        pairs.restore(saved, shuffledIds);
        ASSERT_EQ(pairs.size(), saved.keys.size() + 1);
        for (std::size_t c = 0; c < pairs.size(); ++c)
        {
            const label a = shuffledIds[pairs.first[c]], b = shuffledIds[pairs.second[c]];
            const bool last = GrainPairs<2>::key(a, b) == GrainPairs<2>::key(lastA, lastB);
            EXPECT_EQ(pairs.spring[c], last ? Vector<2>::Zero() : springOf(a, b)) << "ids " << a << ", " << b << ", stride " << stride;
        }
    }
}
