#pragma once
// A set of particles of one kind (water, wall, grain) in structure-of-arrays form, templated on
// the dimension. Every set has the fields "id" (persistent across reordering) and "position";
// models add the fields they need by name.

#include "ParticleField.H"
#include "error/FatalError.H"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sphdem
{

enum class ParticleKind { fluid, wall, grain };
const char* kindName(ParticleKind kind);
ParticleKind kindFromName(const std::string& name, const std::string& file, int line);

template<int Dim>
class ParticleSet
{
public:
    using VectorType = Vector<Dim>;
    static constexpr int dim = Dim;

    ParticleSet(std::string name, ParticleKind kind);
    ParticleSet(const ParticleSet& other);
    ParticleSet& operator=(const ParticleSet&) = delete;
    // Moves keep the field objects (owned through pointers), so the cached id and position stay valid.
    ParticleSet(ParticleSet&&) noexcept = default;
    ParticleSet& operator=(ParticleSet&&) noexcept = default;

    const std::string& name() const { return name_; }
    ParticleKind kind() const { return kind_; }
    std::size_t size() const { return id_->size(); }

    // Appends n particles with fresh ids (fields take their initial values); returns the first index.
    std::size_t append(std::size_t n);
    // Appends the particles of `other`, a set of the same name, kind and fields (another
    // subdomain's piece of this set), ids and all; nextId becomes the larger. FatalError naming
    // `source` if the fields differ.
    void append(const ParticleSet& other, const std::string& source);
    // Keeps the particles whose flag is true (e.g. removal at an outlet), preserving order.
    void keep(const std::vector<char>& flags);
    // Reorders every field: new[i] = old[order[i]] (ids travel with their particles).
    void reorder(const std::vector<std::size_t>& order);

    std::vector<label>& id() { return id_->data(); }
    const std::vector<label>& id() const { return id_->data(); }
    std::vector<VectorType>& position() { return position_->data(); }
    const std::vector<VectorType>& position() const { return position_->data(); }
    label nextId() const { return nextId_; }
    void setNextId(label next) { nextId_ = next; }
    // The lattice spacing the set was made on (0: not known). It is kept in setProperties because
    // the water's masses alone do not give it back once the grains' porosity has changed: a
    // restarted run must keep the first run's smoothing length.
    double spacing() const { return spacing_; }
    void setSpacing(double spacing) { spacing_ = spacing; }

    // Named fields; T is scalar, label or VectorType.
    template<class T> std::vector<T>& addField(const std::string& name, const T& initial = zeroValue<T>());
    template<class T> std::vector<T>& field(const std::string& name);
    template<class T> const std::vector<T>& field(const std::string& name) const;
    bool hasField(const std::string& name) const { return fields_.count(name) > 0; }
    // Field names in the order they were added.
    const std::vector<std::string>& fieldNames() const { return order_; }
    const ParticleFieldBase& fieldBase(const std::string& name) const;
    ParticleFieldBase& fieldBase(const std::string& name);

private:
    template<class T> ParticleField<T>& typed(const std::string& name) const;

    std::string name_;
    ParticleKind kind_;
    label nextId_ = 0;
    double spacing_ = 0;
    std::map<std::string, std::unique_ptr<ParticleFieldBase>> fields_;
    std::vector<std::string> order_;
    ParticleField<label>* id_ = nullptr;
    ParticleField<VectorType>* position_ = nullptr;
};

// ---------------------------------------------------------------- templates

template<int Dim>
template<class T>
ParticleField<T>& ParticleSet<Dim>::typed(const std::string& name) const
{
    const auto it = fields_.find(name);
    if (it == fields_.end())
        throw FatalError("particle set '" + name_ + "' has no field '" + name + "'");
    auto* f = dynamic_cast<ParticleField<T>*>(it->second.get());
    if (!f) throw FatalError("field '" + name + "' of particle set '" + name_ + "' has another value type");
    return *f;
}

template<int Dim>
template<class T>
std::vector<T>& ParticleSet<Dim>::addField(const std::string& name, const T& initial)
{
    if (hasField(name)) return typed<T>(name).data();
    auto f = std::make_unique<ParticleField<T>>(name, id_ ? size() : 0, initial);
    auto& data = f->data();
    fields_.emplace(name, std::move(f));
    order_.push_back(name);
    return data;
}

template<int Dim>
template<class T>
std::vector<T>& ParticleSet<Dim>::field(const std::string& name)
{
    return typed<T>(name).data();
}

template<int Dim>
template<class T>
const std::vector<T>& ParticleSet<Dim>::field(const std::string& name) const
{
    return typed<T>(name).data();
}

extern template class ParticleSet<2>;
extern template class ParticleSet<3>;

}  // namespace sphdem
