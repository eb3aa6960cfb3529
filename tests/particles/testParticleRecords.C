// A particle moves between processes as a record of bytes with every field, in the order of the
// field names: a set that added its fields in another order (another process's) takes it back
// with every value where it was.

#include "particleSet/ParticleRecords.H"

#include <gtest/gtest.h>

using namespace sphdem;

TEST(ParticleRecords, aSetWithItsFieldsInAnotherOrderTakesTheRecordsBack)
{
    ParticleSet<3> a("grains", ParticleKind::grain), b("grains", ParticleKind::grain);
    auto& d = a.addField<scalar>("d");
    auto& n = a.addField<label>("nContacts");
    auto& u = a.addField<Vector<3>>("U");
    b.addField<Vector<3>>("U");
    b.addField<scalar>("d");
    b.addField<label>("nContacts");
    a.append(3);
    for (std::size_t i = 0; i < 3; ++i)
    {
        d[i] = 0.001 * double(i + 1);
        n[i] = label(10 + i);
        u[i] = Vector<3>(double(i), -1.0 / 3.0, 1e-300);
        a.position()[i] = Vector<3>(0.1, 0.2, 0.3 * double(i));
    }
    const ParticleRecords<3> records(a);
    EXPECT_EQ(records.bytes(), sizeof(label) + sizeof(Vector<3>) + sizeof(scalar) + sizeof(label) + sizeof(Vector<3>));
    std::vector<char> bytes;
    records.pack(a, {2, 0}, bytes);
    ASSERT_EQ(bytes.size(), 2 * records.bytes());
    ParticleRecords<3>(b).append(b, bytes.data(), 2);
    ASSERT_EQ(b.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k)
    {
        const std::size_t i = k == 0 ? 2 : 0;
        EXPECT_EQ(b.id()[k], a.id()[i]);
        EXPECT_EQ(b.position()[k], a.position()[i]);
        EXPECT_EQ(b.field<scalar>("d")[k], d[i]);
        EXPECT_EQ(b.field<label>("nContacts")[k], n[i]);
        EXPECT_EQ(b.field<Vector<3>>("U")[k], u[i]) << "bit for bit, down to 1e-300";
    }
    ParticleSet<3> fewer("grains", ParticleKind::grain);
    EXPECT_THROW(ParticleRecords<3>(a).append(fewer, bytes.data(), 2), FatalError) << "a set without the fields is refused";
}
