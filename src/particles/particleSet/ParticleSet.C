#include "ParticleSet.H"
#include "runTimeSelection/RunTimeSelection.H"

#include <algorithm>

namespace sphdem
{

const char* kindName(ParticleKind kind)
{
    switch (kind)
    {
        case ParticleKind::fluid: return "fluid";
        case ParticleKind::wall: return "wall";
        case ParticleKind::grain: return "grain";
    }
    return "?";
}

ParticleKind kindFromName(const std::string& name, const std::string& file, int line)
{
    if (name == "fluid") return ParticleKind::fluid;
    if (name == "wall") return ParticleKind::wall;
    if (name == "grain") return ParticleKind::grain;
    unknownSelection("particle kind", name, {"fluid", "wall", "grain"}, file, line, "entry 'kind'");
}

template<int Dim>
ParticleSet<Dim>::ParticleSet(std::string name, ParticleKind kind) : name_(std::move(name)), kind_(kind)
{
    auto id = std::make_unique<ParticleField<label>>("id", 0, label(-1));
    id_ = id.get();
    fields_.emplace("id", std::move(id));
    order_.push_back("id");
    auto position = std::make_unique<ParticleField<VectorType>>("position", 0, VectorType::Zero());
    position_ = position.get();
    fields_.emplace("position", std::move(position));
    order_.push_back("position");
}

template<int Dim>
ParticleSet<Dim>::ParticleSet(const ParticleSet& other)
    : name_(other.name_), kind_(other.kind_), nextId_(other.nextId_), spacing_(other.spacing_), order_(other.order_)
{
    for (const auto& [name, f] : other.fields_) fields_.emplace(name, f->clone());
    id_ = &typed<label>("id");
    position_ = &typed<VectorType>("position");
}

template<int Dim>
std::size_t ParticleSet<Dim>::append(std::size_t n)
{
    const std::size_t first = size();
    for (auto& item : fields_) item.second->resize(first + n);
    auto& ids = id_->data();
    for (std::size_t i = first; i < first + n; ++i) ids[i] = nextId_++;
    return first;
}

template<int Dim>
void ParticleSet<Dim>::append(const ParticleSet& other, const std::string& source)
{
    const auto fieldsOf = [](const ParticleSet& s) {
        std::map<std::string, FieldType> types;
        for (const auto& [name, f] : s.fields_) types.emplace(name, f->type());
        return types;
    };
    if (other.kind_ != kind_ || fieldsOf(other) != fieldsOf(*this))
        throw FatalError(source, 0, "particle set '" + other.name_ + "' has another kind or other fields than the '" + name_
                                        + "' it is merged with");
    for (auto& [name, f] : fields_) f->append(*other.fields_.at(name));
    nextId_ = std::max(nextId_, other.nextId_);
}

template<int Dim>
void ParticleSet<Dim>::keep(const std::vector<char>& flags)
{
    std::vector<std::size_t> order;
    order.reserve(size());
    for (std::size_t i = 0; i < flags.size(); ++i)
        if (flags[i]) order.push_back(i);
    reorder(order);
}

template<int Dim>
void ParticleSet<Dim>::reorder(const std::vector<std::size_t>& order)
{
    for (auto& item : fields_) item.second->permute(order);
}

template<int Dim>
const ParticleFieldBase& ParticleSet<Dim>::fieldBase(const std::string& name) const
{
    const auto it = fields_.find(name);
    if (it == fields_.end()) throw FatalError("particle set '" + name_ + "' has no field '" + name + "'");
    return *it->second;
}

template<int Dim>
ParticleFieldBase& ParticleSet<Dim>::fieldBase(const std::string& name)
{
    return const_cast<ParticleFieldBase&>(static_cast<const ParticleSet&>(*this).fieldBase(name));
}

template class ParticleSet<2>;
template class ParticleSet<3>;

}  // namespace sphdem
