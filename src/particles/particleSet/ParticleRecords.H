#pragma once
// The particles of a set as records of bytes, one per particle with every field (in the order of
// the field names, so that processes whose sets added their fields in another order agree): what
// moves a particle, or a copy of it, from one process to another.

#include "ParticleSet.H"

#include <string>
#include <vector>

namespace sphdem
{

template<int Dim>
class ParticleRecords
{
public:
    // The layout of `set`'s records.
    explicit ParticleRecords(const ParticleSet<Dim>& set);

    std::size_t bytes() const { return bytes_; }
    // The records of set[indices[k]], one after another.
    void pack(const ParticleSet<Dim>& set, const std::vector<std::size_t>& indices, std::vector<char>& out) const;
    // Appends n records to `set` (a set with the same fields as the layout's).
    void append(ParticleSet<Dim>& set, const char* records, std::size_t n) const;

private:
    std::vector<std::string> names_;
    std::vector<std::size_t> offsets_;
    std::size_t bytes_ = 0;
};

extern template class ParticleRecords<2>;
extern template class ParticleRecords<3>;

}  // namespace sphdem
