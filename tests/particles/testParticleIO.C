// Native restart files round-trip bit-exactly (ascii and binary); broken files give clear errors;
// VTK output reads back with VTK's XML reader through Debian's python3-vtk9; time directories
// and .pvd series are written atomically and survive restarts.

#include "io/NativeFieldIO.H"
#include "io/ParticleOutput.H"
#include "io/VTKWriter.H"
#include "dictionary/Dictionary.H"
#include "fileOps/fileOps.H"
#include "testHelpers.H"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <random>
#include <unistd.h>

using namespace sphdem;
using sphdem::test::errorOf;
using sphdem::test::scratchDirectory;
namespace fs = std::filesystem;

namespace
{

template<int Dim>
ParticleSet<Dim> randomSet(std::size_t n)
{
    ParticleSet<Dim> set("water", ParticleKind::fluid);
    set.append(n);
    auto& p = set.template addField<scalar>("p");
    auto& U = set.template addField<Vector<Dim>>("U");
    auto& flag = set.template addField<label>("flag");
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(-1, 1);
    for (std::size_t i = 0; i < n; ++i)
    {
        for (int k = 0; k < Dim; ++k)
        {
            set.position()[i][k] = u(rng);
            U[i][k] = u(rng) * 1e-7;  // values with long decimal expansions
        }
        p[i] = std::exp(30 * u(rng));
        flag[i] = label(rng() % 1000) - 500;
    }
    set.reorder([&] {
        std::vector<std::size_t> order(n);
        for (std::size_t i = 0; i < n; ++i) order[i] = n - 1 - i;  // ids no longer equal indices
        return order;
    }());
    return set;
}

template<class T>
bool bitwiseEqual(const std::vector<T>& a, const std::vector<T>& b)
{
    // memcmp must not see an empty vector's data(), which may be null.
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

template<int Dim>
void roundTrip(StreamFormat format, std::size_t n = 1000)
{
    const fs::path dir = scratchDirectory("roundTrip");
    const ParticleSet<Dim> set = randomSet<Dim>(n);
    writeParticleSet(set, dir / "0.5" / "water", "0.5/water", format);
    const ParticleSet<Dim> back = readParticleSet<Dim>(dir / "0.5" / "water", "water");
    EXPECT_EQ(back.kind(), ParticleKind::fluid);
    EXPECT_EQ(back.nextId(), set.nextId());
    EXPECT_EQ(back.fieldNames(), set.fieldNames());
    EXPECT_TRUE(bitwiseEqual(back.id(), set.id()));
    EXPECT_TRUE(bitwiseEqual(back.position(), set.position()));
    EXPECT_TRUE(bitwiseEqual(back.template field<scalar>("p"), set.template field<scalar>("p")));
    EXPECT_TRUE(bitwiseEqual(back.template field<Vector<Dim>>("U"), set.template field<Vector<Dim>>("U")));
    EXPECT_TRUE(bitwiseEqual(back.template field<label>("flag"), set.template field<label>("flag")));
    fs::remove_all(dir);
}

}  // namespace

TEST(ParticleIO, asciiRoundTripIsBitExact2D) { roundTrip<2>(StreamFormat::ascii); }
TEST(ParticleIO, asciiRoundTripIsBitExact3D) { roundTrip<3>(StreamFormat::ascii); }
TEST(ParticleIO, binaryRoundTripIsBitExact2D) { roundTrip<2>(StreamFormat::binary); }
TEST(ParticleIO, binaryRoundTripIsBitExact3D) { roundTrip<3>(StreamFormat::binary); }
// A subdomain may hold none of a set's particles (decomposePar writes the set anyway).
TEST(ParticleIO, anEmptySetRoundTrips)
{
    roundTrip<2>(StreamFormat::binary, 0);
    roundTrip<2>(StreamFormat::ascii, 0);
}

TEST(ParticleIO, asciiFieldsAreOpenFOAMFieldFiles)
{
    const fs::path dir = scratchDirectory("format");
    const ParticleSet<3> set = randomSet<3>(5);
    writeParticleSet(set, dir / "water", "0/water", StreamFormat::ascii);
    // Our own dictionary reader sees an OpenFOAM header, the count and a list.
    const std::string text = readTextFile(dir / "water" / "U");
    EXPECT_NE(text.find("class       vectorField;"), std::string::npos);
    EXPECT_NE(text.find("\n5\n(\n("), std::string::npos);
    const Dictionary props = Dictionary::read(dir / "water" / "setProperties");
    EXPECT_EQ(props.get<label>("size"), 5);
    EXPECT_EQ(props.get<std::string>("kind"), "fluid");
    fs::remove_all(dir);
}

TEST(ParticleIO, brokenFilesGiveClearErrors)
{
    const fs::path dir = scratchDirectory("broken");
    const ParticleSet<2> set = randomSet<2>(10);
    writeParticleSet(set, dir / "water", "0/water", StreamFormat::binary);
    // Truncated binary data.
    std::string text = readTextFile(dir / "water" / "p");
    std::ofstream(dir / "water" / "p", std::ios::binary) << text.substr(0, text.size() - 20);
    std::string e = errorOf([&] { readParticleSet<2>(dir / "water", "water"); });
    EXPECT_NE(e.find("water/p: binary data is truncated: expected 10 values"), std::string::npos) << e;
    // Wrong number of ascii values.
    writeParticleSet(set, dir / "water", "0/water", StreamFormat::ascii);
    text = readTextFile(dir / "water" / "p");
    std::ofstream(dir / "water" / "p") << text.replace(text.find("\n10\n"), 4, "\n11\n");
    e = errorOf([&] { readParticleSet<2>(dir / "water", "water"); });
    EXPECT_NE(e.find("expected 11 values, found 10"), std::string::npos) << e;
    // A 2D set read by a 3D case.
    writeParticleSet(set, dir / "water", "0/water", StreamFormat::ascii);
    e = errorOf([&] { readParticleSet<3>(dir / "water", "water"); });
    EXPECT_NE(e.find("setProperties:"), std::string::npos) << e;
    EXPECT_NE(e.find("the case is 3D but this set was written in 2D"), std::string::npos) << e;
    // A missing field file.
    fs::remove(dir / "water" / "U");
    e = errorOf([&] { readParticleSet<2>(dir / "water", "water"); });
    EXPECT_NE(e.find("water/U: cannot open file"), std::string::npos) << e;
    fs::remove_all(dir);
}

TEST(ParticleIO, timeDirectoriesAreWrittenAtomically)
{
    const fs::path dir = scratchDirectory("atomic");
    const ParticleSet<2> set = randomSet<2>(100);
    writeTimeDirectory(dir / "0.1", [&](const fs::path& tmp) { writeParticleSet(set, tmp / "water", "0.1/water", StreamFormat::ascii); });
    EXPECT_TRUE(fs::exists(dir / "0.1" / "water" / "position"));
    // A write that fails half-way leaves the previous complete directory in place.
    EXPECT_THROW(writeTimeDirectory(dir / "0.1", [&](const fs::path& tmp) {
                     writeParticleSet(set, tmp / "water", "0.1/water", StreamFormat::ascii);
                     throw FatalError("simulated crash during the write");
                 }),
                 FatalError);
    EXPECT_TRUE(fs::exists(dir / "0.1" / "water" / "setProperties"));
    EXPECT_EQ(readParticleSet<2>(dir / "0.1" / "water", "water").size(), 100u);
    EXPECT_FALSE(fs::exists(dir / "0.1.tmp")) << "a write that failed with an error left its half";
    for (const auto& item : fs::recursive_directory_iterator(dir / "0.1"))
        EXPECT_EQ(item.path().extension(), item.path().extension() == ".tmp" ? ".never" : item.path().extension());
    fs::remove_all(dir);
}

TEST(ParticleIO, vtpReadsBackWithVTK)
{
    if (std::system(SPHDEM_PYTHON " -c 'import vtk' > /dev/null 2>&1") != 0)
        GTEST_SKIP() << "needs Debian's python3-vtk9";
    const fs::path dir = scratchDirectory("vtp");
    const ParticleSet<2> set = randomSet<2>(500);
    writeVTP(set, dir / "water_0.vtp");
    const fs::path json = dir / "out.json";
    ASSERT_EQ(std::system((std::string(SPHDEM_PYTHON) + " " + SPHDEM_READ_VTP_SCRIPT + " " + (dir / "water_0.vtp").string()
                           + " > " + json.string()).c_str()),
              0);
    const std::string out = readTextFile(json);
    EXPECT_NE(out.find("\"points\": 500"), std::string::npos) << out;
    EXPECT_NE(out.find("\"verts\": 500"), std::string::npos) << out;
    // Sums computed here and by VTK agree to round-off of 500 additions (1e-12 relative).
    double pSum = 0, idSum = 0;
    for (std::size_t i = 0; i < set.size(); ++i) pSum += set.field<scalar>("p")[i], idSum += double(set.id()[i]);
    const auto number = [&](const std::string& key) {
        const auto at = out.find("\"" + key + "\"");
        const auto sum = out.find("\"sum\": ", at) + 7;
        return std::stod(out.substr(sum + (out[sum] == '[' ? 1 : 0)));
    };
    EXPECT_NEAR(number("p"), pSum, 1e-12 * std::abs(pSum));
    EXPECT_NEAR(number("id"), idSum, 1e-12 * idSum);
    EXPECT_NE(out.find("\"U\": {\"components\": 3"), std::string::npos) << out;
    EXPECT_NE(out.find("\"type\": \"long"), std::string::npos) << "ids are 64-bit integers: " << out;
    fs::remove_all(dir);
}

TEST(ParticleIO, pvdSeriesContinuesAcrossARestart)
{
    const fs::path dir = scratchDirectory("pvd");
    {
        PVDSeries series(dir / "water.pvd", 0);
        for (int i = 0; i <= 4; ++i) series.add(0.1 * i, "water_" + std::to_string(i) + ".vtp");
    }
    // Restart from t = 0.2: later entries were superseded, earlier ones and the start state stay;
    // the start time written again replaces its dataset.
    PVDSeries restarted(dir / "water.pvd", 0.2);
    ASSERT_EQ(restarted.entries().size(), 3u);
    restarted.add(0.2, "water_2b.vtp");
    EXPECT_EQ(PVDSeries(dir / "water.pvd", 1e9).entries().size(), 3u);
    const std::string text = readTextFile(dir / "water.pvd");
    EXPECT_NE(text.find("timestep=\"0.10000000000000001\""), std::string::npos) << text;
    EXPECT_NE(text.find("water_2b.vtp"), std::string::npos) << text;
    EXPECT_EQ(text.find("water_2.vtp"), std::string::npos) << text;
    fs::remove_all(dir);
}

// A kill after a time directory is renamed but before its .vtp is written leaves the series
// without that time; the run continued from it writes it (and leaves whole series alone).
TEST(ParticleIO, resumeFillsTheStartTimeMissingFromTheSeries)
{
    const fs::path dir = scratchDirectory("resume");
    const ParticleSet<2> water = randomSet<2>(50);
    const std::vector<const ParticleSet<2>*> sets{&water};
    {
        ParticleOutput<2> first(dir, 0);
        first.write("0", 0, 0, StreamFormat::binary, sets);
    }
    writeTimeDirectory(dir / "0.1", [&](const fs::path& tmp) { writeParticleSet(water, tmp / "water", "0.1/water", StreamFormat::binary); });
    ParticleOutput<2> continued(dir, 0.1);
    continued.resume(0.1, 7, sets);
    const auto entries = PVDSeries(dir / "VTK" / "water.pvd", 1e9).entries();
    ASSERT_EQ(entries.size(), 2u);
    EXPECT_EQ(entries.back().second, "water_7.vtp");
    EXPECT_TRUE(fs::exists(dir / "VTK" / "water_7.vtp"));
    // Resumed again from the same time: nothing to do, the file stays the one written.
    const auto stamp = fs::last_write_time(dir / "VTK" / "water_7.vtp");
    ParticleOutput<2>(dir, 0.1).resume(0.1, 8, sets);
    EXPECT_FALSE(fs::exists(dir / "VTK" / "water_8.vtp"));
    EXPECT_EQ(fs::last_write_time(dir / "VTK" / "water_7.vtp"), stamp);
    fs::remove_all(dir);
}

// A time directory's subdirectories are its sets: one without setProperties is refused (skipping
// it ran a case on without its water), but what an interrupted rewrite of a set leaves
// (<set>.tmp, <set>.old) is passed over.
TEST(ParticleIO, aSetWithoutSetPropertiesIsRefusedButLeftoversArePassedOver)
{
    const fs::path dir = scratchDirectory("setDirs");
    writeParticleSet(randomSet<2>(20), dir / "water", "0/water", StreamFormat::ascii);
    fs::create_directories(dir / "uniform");
    fs::create_directories(dir / "water.tmp");
    fs::create_directories(dir / "water.old");
    EXPECT_EQ(readTimeDirectory<2>(dir).size(), 1u);
    fs::create_directories(dir / "beads");
    const std::string e = errorOf([&] { readTimeDirectory<2>(dir); });
    EXPECT_NE(e.find("beads/setProperties: not found"), std::string::npos) << e;
    fs::remove_all(dir);
}
