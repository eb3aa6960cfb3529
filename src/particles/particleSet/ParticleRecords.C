#include "ParticleRecords.H"

#include <algorithm>

namespace sphdem
{

template<int Dim>
ParticleRecords<Dim>::ParticleRecords(const ParticleSet<Dim>& set) : names_(set.fieldNames())
{
    std::sort(names_.begin(), names_.end());
    for (const std::string& name : names_)
    {
        offsets_.push_back(bytes_);
        bytes_ += set.fieldBase(name).valueBytes();
    }
}

template<int Dim>
void ParticleRecords<Dim>::pack(const ParticleSet<Dim>& set, const std::vector<std::size_t>& indices, std::vector<char>& out) const
{
    out.resize(indices.size() * bytes_);
    for (std::size_t f = 0; f < names_.size(); ++f)
    {
        const ParticleFieldBase& field = set.fieldBase(names_[f]);
        for (std::size_t k = 0; k < indices.size(); ++k) field.copyValue(indices[k], out.data() + k * bytes_ + offsets_[f]);
    }
}

template<int Dim>
void ParticleRecords<Dim>::append(ParticleSet<Dim>& set, const char* records, std::size_t n) const
{
    if (set.fieldNames().size() != names_.size())
        throw FatalError("particle set '" + set.name() + "' has " + std::to_string(set.fieldNames().size())
                         + " fields, the records it receives " + std::to_string(names_.size()));
    for (std::size_t f = 0; f < names_.size(); ++f)
    {
        ParticleFieldBase& field = set.fieldBase(names_[f]);
        for (std::size_t k = 0; k < n; ++k) field.appendValue(records + k * bytes_ + offsets_[f]);
    }
}

template class ParticleRecords<2>;
template class ParticleRecords<3>;

}  // namespace sphdem
