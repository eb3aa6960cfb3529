// Decomposition: Zoltan's partitions balance the sets' weights in compact subdomains, a time
// decomposed and reconstructed is the same time, and bad input is refused before anything is
// written.

#include "CaseDecomposition.H"
#include "GhostLayer.H"
#include "ZoltanPartition.H"
#include "fileOps/fileOps.H"
#include "solver/ContactHistoryFile.H"
#include "testHelpers.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <numeric>
#include <random>
#include <set>

using namespace sphdem;
namespace fs = std::filesystem;

namespace
{

DecompositionSettings settingsFrom(const fs::path& dir, const std::string& body)
{
    std::ofstream(dir / "decomposeParDict") << body;
    return DecompositionSettings::read(dir / "decomposeParDict");
}

// An nx by ny lattice of unit spacing.
std::vector<Vector<2>> lattice(int nx, int ny)
{
    std::vector<Vector<2>> x;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) x.emplace_back(i, j);
    return x;
}

// Lattice points with a 4-neighbour in another part: the particles whose interactions would
// cross a seam (the ghost layer's size).
std::size_t seamPoints(const std::vector<int>& part, int nx, int ny)
{
    std::size_t n = 0;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
        {
            const int p = part[std::size_t(j * nx + i)];
            const auto other = [&](int a, int b) { return a >= 0 && a < nx && b >= 0 && b < ny && part[std::size_t(b * nx + a)] != p; };
            n += other(i - 1, j) || other(i + 1, j) || other(i, j - 1) || other(i, j + 1);
        }
    return n;
}

double largestOverMean(const std::vector<int>& part, const std::vector<double>& w, int parts)
{
    std::vector<double> sum(std::size_t(parts), 0);
    for (std::size_t i = 0; i < part.size(); ++i) sum[std::size_t(part[i])] += w[i];
    return *std::max_element(sum.begin(), sum.end()) / (std::accumulate(sum.begin(), sum.end(), 0.0) / parts);
}

}  // namespace

// Every method balances the weights to Zoltan's tolerance, plus one particle (a cut cannot split
// one), and keeps the seams short. With the left third three times heavier, bisection cuts at
// x = 16.7, then the left box at y = 20 and the right one at x = 38: 2 (40 + 17 + 40) = 194 seam
// points (rcb and rib measure 192), where a scattered partition has about 3/4 of the 2400. The
// bound allows 15% for cuts that split a row; a Hilbert curve's cuts are stepped (248 measured).
TEST(Decomposition, everyMethodBalancesTheWeightsInCompactSubdomains)
{
    const fs::path dir = test::scratchDirectory("decompositionMethods");
    const auto x = lattice(60, 40);
    std::vector<double> w(x.size(), 1.0);
    for (std::size_t i = 0; i < x.size(); ++i)
        if (x[i][0] < 20) w[i] = 3;  // a heavier third (grains among the water)
    for (const std::string method : {"rcb", "rib", "hsfc"})
    {
        const auto s = settingsFrom(dir, "numberOfSubdomains 4; method " + method + "; imbalanceTolerance 1.02;");
        const std::vector<int> part = partitionPoints<2>(x, w, s);
        EXPECT_EQ(*std::minmax_element(part.begin(), part.end()).first, 0) << method;
        EXPECT_EQ(*std::minmax_element(part.begin(), part.end()).second, 3) << method;
        EXPECT_LE(largestOverMean(part, w, 4), 1.02 + 3.0 / (double(x.size()) * 5 / 3 / 4)) << method;
        EXPECT_LE(seamPoints(part, 60, 40), method == "hsfc" ? 300u : 225u) << method;
        EXPECT_EQ(partitionPoints<2>(x, w, s), part) << method << " is not deterministic";
    }
}

// rectilinearBlocks: every cut runs through the whole domain, so the parts form a grid.
TEST(Decomposition, rectilinearBlocksCutThroughTheWholeDomain)
{
    const fs::path dir = test::scratchDirectory("decompositionRectilinear");
    const auto x = lattice(64, 64);
    const std::vector<double> w(x.size(), 1.0);
    const auto s = settingsFrom(dir, "numberOfSubdomains 4; method rcb; rcbCoeffs { rectilinearBlocks yes; }");
    const std::vector<int> part = partitionPoints<2>(x, w, s);
    // In a grid of blocks, the part of (i, j) is fixed by the part of (i, 0) and of (0, j).
    std::map<std::pair<int, int>, std::set<int>> parts;
    for (std::size_t k = 0; k < x.size(); ++k)
        parts[{part[std::size_t(int(x[k][0]))], part[std::size_t(64 * int(x[k][1]))]}].insert(part[k]);
    for (const auto& [key, p] : parts) EXPECT_EQ(p.size(), 1u);
}

// Two halves of a 60 x 40 lattice of unit spacing, cut at x = 29.5, with a range of 2.5: each
// half needs the other's two nearest columns (distances 1 and 2; the third is at 3), 80
// particles, counted once although each lies within range of several.
TEST(Decomposition, ghostsAreTheParticlesWithinRangeOfAnotherSubdomain)
{
    const auto x = lattice(60, 40);
    std::vector<int> part(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) part[i] = x[i][0] < 29.5 ? 0 : 1;
    EXPECT_EQ(ghostsPerSubdomain<2>(x, part, 2, 2.5), (std::vector<std::size_t>{80, 80}));
    EXPECT_EQ(ghostsPerSubdomain<2>(x, part, 2, 0.9), (std::vector<std::size_t>{0, 0})) << "closer than the spacing";
    // A third subdomain, the upper right quarter (x >= 30, y >= 20): its ghosts are column 29 for
    // y >= 18 and column 28 for y >= 19 of subdomain 0 (the corner's diagonals reach 2.24), and
    // rows 18 and 19 of subdomain 1: 22 + 21 + 60.
    for (std::size_t i = 0; i < x.size(); ++i)
        if (x[i][0] >= 29.5 && x[i][1] >= 19.5) part[i] = 2;
    const auto three = ghostsPerSubdomain<2>(x, part, 3, 2.5);
    EXPECT_EQ(three[0], 80u);
    EXPECT_EQ(three[2], 22u + 21u + 60u);
    EXPECT_EQ(three[1], 22u + 21u + 60u) << "the same corner seen from below";
}

TEST(Decomposition, badDictionariesNameTheEntry)
{
    const fs::path dir = test::scratchDirectory("decompositionErrors");
    const std::string unknown = test::errorOf([&] { settingsFrom(dir, "numberOfSubdomains 2; method scotch;"); });
    EXPECT_NE(unknown.find("scotch"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("(hsfc rcb rib)"), std::string::npos) << unknown;
    const std::string none = test::errorOf([&] { settingsFrom(dir, "numberOfSubdomains 0; method rcb;"); });
    EXPECT_NE(none.find("numberOfSubdomains"), std::string::npos) << none;
    const std::string misspelt = test::errorOf([&] { settingsFrom(dir, "numberOfSubdomains 2; method rcb; rcbCoeffs { rectilinearBlock yes; }"); });
    EXPECT_NE(misspelt.find("rectilinearBlocks"), std::string::npos) << misspelt;
    const auto s = settingsFrom(dir, "numberOfSubdomains 2; method rcb; weights { beads 2; }");
    const std::string weights = test::errorOf([&] { s.checkWeights({"water", "walls"}, "0"); });
    EXPECT_NE(weights.find("weights.beads"), std::string::npos) << weights;
    EXPECT_NE(weights.find("(water walls)"), std::string::npos) << weights;
}

namespace
{

// A 2D case time: water in a shuffled id order (as a run's sort by cell leaves it), walls, and
// grains with a contact history and an empty corner.
struct CaseTime
{
    fs::path dir;
    ContactHistoryFile<2> history;
};

ParticleSet<2> makeSet(const std::string& name, ParticleKind kind, std::size_t n, std::mt19937& rng, double xMax)
{
    ParticleSet<2> set(name, kind);
    set.append(n);
    auto& p = set.template addField<scalar>("p");
    auto& U = set.template addField<Vector<2>>("U");
    auto& flag = set.template addField<label>("flag");
    std::uniform_real_distribution<double> u(0, 1);
    for (std::size_t i = 0; i < n; ++i)
    {
        set.position()[i] = Vector<2>(xMax * u(rng), u(rng));
        p[i] = u(rng) * 1e3 / 3;  // digits that only a bit-exact copy keeps
        U[i] = Vector<2>(u(rng), -u(rng));
        flag[i] = label(i % 7);
    }
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::shuffle(order.begin(), order.end(), rng);
    set.reorder(order);
    set.setSpacing(0.01);
    return set;
}

CaseTime writeCaseTime(const std::string& name)
{
    CaseTime c{test::scratchDirectory(name), {}};
    std::mt19937 rng(7);
    const ParticleSet<2> water = makeSet("water", ParticleKind::fluid, 900, rng, 2.0);
    const ParticleSet<2> walls = makeSet("walls", ParticleKind::wall, 300, rng, 2.0);
    ParticleSet<2> grains = makeSet("grains", ParticleKind::grain, 400, rng, 0.5);  // only at the left
    grains.addField<scalar>("d", 0.003);
    // What the interaction range is read from (InteractionRange.H).
    fs::create_directories(c.dir / "system");
    fs::create_directories(c.dir / "constant");
    std::ofstream(c.dir / "system" / "sphSchemes") << "kernel quinticSpline; smoothingLengthRatio 1.2;\n";
    std::ofstream(c.dir / "constant" / "demProperties")
        << "contactModel { normal linear; tangential linear; }\nneighbourSkin 0.2;\n"
           "grainGrain { stiffness 1e4; restitution 0.5; friction 0.3; }\n";
    std::ofstream(c.dir / "constant" / "couplingProperties") << "dragModel DiFelice; couplingLength 3;\n";
    for (label a = 0; a < 400; a += 3)
    {
        const label b = (a * 17 + 5) % 400;
        if (a == b) continue;
        c.history.grainPairs.push_back({std::min(a, b), std::max(a, b)});
        c.history.grainPairSprings.emplace_back(1e-6 * double(a), 2e-7);
    }
    for (label a = 1; a < 400; a += 11) c.history.wallContacts.push_back({a, 0, a % 5}), c.history.wallContactSprings.emplace_back(3e-7, -1e-6 * double(a));
    writeTimeDirectory(c.dir / "0.5", [&](const fs::path& tmp) {
        for (const ParticleSet<2>* s : std::initializer_list<const ParticleSet<2>*>{&water, &walls, &grains}) writeParticleSet(*s, tmp / s->name(), "0.5/" + s->name(), StreamFormat::ascii);
        c.history.write(tmp / "grains" / "contactHistory");
        fs::create_directories(tmp / "uniform");
        std::ofstream(tmp / "uniform" / "time") << "value 0.5;\nindex 42;\n";
    });
    return c;
}

void expectSameSortedById(const ParticleSet<2>& a, const ParticleSet<2>& b)
{
    ASSERT_EQ(a.size(), b.size()) << a.name();
    std::vector<std::size_t> order(a.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return a.id()[i] < a.id()[j]; });
    ParticleSet<2> sorted(a);
    sorted.reorder(order);
    EXPECT_EQ(sorted.fieldNames(), b.fieldNames());
    EXPECT_EQ(sorted.id(), b.id()) << a.name();
    EXPECT_EQ(sorted.position(), b.position()) << a.name();
    EXPECT_EQ(sorted.field<scalar>("p"), b.field<scalar>("p")) << a.name();
    EXPECT_EQ(sorted.field<Vector<2>>("U"), b.field<Vector<2>>("U")) << a.name();
    EXPECT_EQ(sorted.field<label>("flag"), b.field<label>("flag")) << a.name();
    EXPECT_EQ(a.nextId(), b.nextId());
    EXPECT_EQ(a.spacing(), b.spacing());
}

}  // namespace

// Decomposed into 3 and merged back: every particle once, bit for bit, every contact with the
// subdomains of its grains and back once; uniform/ travels.
TEST(Decomposition, aDecomposedTimeReconstructsBitForBit)
{
    const CaseTime c = writeCaseTime("decompositionRoundTrip");
    const auto s = settingsFrom(c.dir, "numberOfSubdomains 3; method rcb;");
    const auto cut = decomposeTime<2>(c.dir, "0.5", s);
    // The water's list: 1.1 x 3 h x 1.2 x 0.01 m; grains: 0.003 m (1 + 0.2); coupling 3 x 0.003 m.
    EXPECT_NEAR(cut.range.waterPairs, 0.0396, 1e-12);
    EXPECT_NEAR(cut.range.grainContact, 0.0036, 1e-12);
    EXPECT_NEAR(cut.range.coupling, 0.009, 1e-12);
    EXPECT_EQ(cut.range.widest(), cut.range.waterPairs);
    const auto summary = writeSubdomains(c.dir, cut, s, StreamFormat::binary);
    ASSERT_EQ(summary.size(), 3u);
    std::size_t grainsSeen = 0;
    for (int p = 0; p < 3; ++p)
    {
        const fs::path t = processorDirectory(c.dir, p) / "0.5";
        EXPECT_TRUE(fs::exists(t / "uniform" / "time"));
        const ParticleSet<2> grains = readParticleSet<2>(t / "grains", "grains");
        grainsSeen += grains.size();
        const std::set<label> owned(grains.id().begin(), grains.id().end());
        const auto h = ContactHistoryFile<2>::read(t / "grains" / "contactHistory");
        for (const auto& [a, b] : h.grainPairs) EXPECT_TRUE(owned.count(a) || owned.count(b));
        const auto expected = c.history.subset([&](label id) { return owned.count(id) > 0; });
        EXPECT_EQ(h.grainPairs.size(), expected.grainPairs.size());
        EXPECT_EQ(h.wallContacts.size(), expected.wallContacts.size());
    }
    EXPECT_EQ(grainsSeen, 400u);
    EXPECT_EQ(processorCount(c.dir), 3);

    const auto original = readTimeDirectory<2>(c.dir / "0.5");
    fs::remove_all(c.dir / "0.5");
    const auto counts = reconstructTime<2>(c.dir, "0.5", 3, StreamFormat::ascii);
    EXPECT_EQ(counts.at("water"), 900u);
    const auto merged = readTimeDirectory<2>(c.dir / "0.5");
    ASSERT_EQ(merged.size(), original.size());
    for (std::size_t k = 0; k < merged.size(); ++k) expectSameSortedById(original[k], merged[k]);
    auto sortedHistory = ContactHistoryFile<2>{};
    sortedHistory.merge(c.history);
    const auto h = ContactHistoryFile<2>::read(c.dir / "0.5" / "grains" / "contactHistory");
    EXPECT_EQ(h.grainPairs, sortedHistory.grainPairs);
    EXPECT_EQ(h.grainPairSprings, sortedHistory.grainPairSprings);
    EXPECT_EQ(h.wallContacts, sortedHistory.wallContacts);
    EXPECT_EQ(h.wallContactSprings, sortedHistory.wallContactSprings);
    EXPECT_TRUE(fs::exists(c.dir / "0.5" / "uniform" / "time"));
}

// A subdomain that lost a set, or a file decomposePar does not know, stops with its path and
// writes nothing.
TEST(Decomposition, damagedInputIsRefusedBeforeAnythingIsWritten)
{
    const CaseTime c = writeCaseTime("decompositionDamaged");
    const auto s = settingsFrom(c.dir, "numberOfSubdomains 2; method hsfc;");
    std::ofstream(c.dir / "0.5" / "water" / "notes.txt") << "x";
    const std::string unknownFile = test::errorOf([&] { decomposeTime<2>(c.dir, "0.5", s); });
    EXPECT_NE(unknownFile.find("notes.txt"), std::string::npos) << unknownFile;
    fs::remove(c.dir / "0.5" / "water" / "notes.txt");
    const fs::path history = c.dir / "0.5" / "grains" / "contactHistory";
    const std::string whole = readTextFile(history);
    std::ofstream(history) << whole.substr(0, whole.size() / 2);
    const std::string truncated = test::errorOf([&] { decomposeTime<2>(c.dir, "0.5", s); });
    EXPECT_NE(truncated.find("contactHistory"), std::string::npos) << truncated;
    std::ofstream(history) << whole;
    EXPECT_EQ(processorCount(c.dir), 0) << "a refused decomposition wrote subdomains";
    writeSubdomains(c.dir, decomposeTime<2>(c.dir, "0.5", s), s, StreamFormat::ascii);

    fs::remove_all(processorDirectory(c.dir, 1) / "0.5" / "grains");
    fs::rename(c.dir / "0.5", c.dir / "kept");
    const std::string lost = test::errorOf([&] { reconstructTime<2>(c.dir, "0.5", 2, StreamFormat::ascii); });
    EXPECT_NE(lost.find("processor1"), std::string::npos) << lost;
    EXPECT_FALSE(fs::exists(c.dir / "0.5"));

    fs::create_directories(c.dir / "processor3");
    const std::string gap = test::errorOf([&] { processorCount(c.dir); });
    EXPECT_NE(gap.find("processor2"), std::string::npos) << gap;
}
