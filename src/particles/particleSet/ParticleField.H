#pragma once
// A named per-particle field: one contiguous array per field (structure of arrays), so every sweep
// streams only the fields it uses.

#include "parallel/WaitPolicy.H"
#include "primitives/Vector.H"

#include <cstring>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace sphdem
{

// The value types a particle field may hold (what the writers and readers know).
enum class FieldType { scalar, label, vector };

class ParticleFieldBase
{
public:
    explicit ParticleFieldBase(std::string name) : name_(std::move(name)) {}
    virtual ~ParticleFieldBase() = default;

    const std::string& name() const { return name_; }
    virtual FieldType type() const = 0;
    virtual std::size_t size() const = 0;
    virtual void resize(std::size_t n) = 0;
    // new[i] = old[order[i]]
    virtual void permute(const std::vector<std::size_t>& order) = 0;
    // Appends the values of `tail`, a field of the same type (another subdomain's piece).
    virtual void append(const ParticleFieldBase& tail) = 0;
    virtual std::unique_ptr<ParticleFieldBase> clone() const = 0;
    // One particle's value as bytes, for messages between processes (every value type is a
    // plain array of numbers): the bytes per value, a copy out and an append from a copy.
    virtual std::size_t valueBytes() const = 0;
    virtual void copyValue(std::size_t i, char* out) const = 0;
    virtual void appendValue(const char* in) = 0;

private:
    std::string name_;
};

// The zero of a field type (Eigen's default constructor leaves vectors uninitialised).
template<class T> T zeroValue()
{
    if constexpr (std::is_arithmetic_v<T>) return T(0);
    else return T::Zero();
}

template<class T> struct FieldTypeOf;
template<> struct FieldTypeOf<scalar> { static constexpr FieldType value = FieldType::scalar; };
template<> struct FieldTypeOf<label> { static constexpr FieldType value = FieldType::label; };
template<int Dim> struct FieldTypeOf<Vector<Dim>> { static constexpr FieldType value = FieldType::vector; };

template<class T>
class ParticleField : public ParticleFieldBase
{
public:
    ParticleField(std::string name, std::size_t n, const T& initial)
        : ParticleFieldBase(std::move(name)), initial_(initial), data_(n, initial)
    {}

    FieldType type() const override { return FieldTypeOf<T>::value; }
    std::size_t size() const override { return data_.size(); }
    void resize(std::size_t n) override { data_.resize(n, initial_); }
    void permute(const std::vector<std::size_t>& order) override
    {
        scratch_.resize(order.size());
#pragma omp parallel for schedule(static) if (worthThreading(order.size()))
        for (long i = 0; i < long(order.size()); ++i) scratch_[std::size_t(i)] = data_[order[std::size_t(i)]];
        data_.swap(scratch_);
    }
    void append(const ParticleFieldBase& tail) override
    {
        const auto& values = static_cast<const ParticleField<T>&>(tail).data_;
        data_.insert(data_.end(), values.begin(), values.end());
    }
    std::unique_ptr<ParticleFieldBase> clone() const override
    {
        auto copy = std::make_unique<ParticleField<T>>(name(), 0, initial_);
        copy->data_ = data_;  // (not the reordering's scratch: a copy for a write would double its memory)
        return copy;
    }
    std::size_t valueBytes() const override { return sizeof(T); }
    void copyValue(std::size_t i, char* out) const override { std::memcpy(out, &data_[i], sizeof(T)); }
    void appendValue(const char* in) override
    {
        data_.emplace_back();
        std::memcpy(static_cast<void*>(&data_.back()), in, sizeof(T));  // a plain array of numbers
    }

    std::vector<T>& data() { return data_; }
    const std::vector<T>& data() const { return data_; }

private:
    T initial_;
    std::vector<T> data_;
    std::vector<T> scratch_;  // kept, so that reordering every few steps allocates nothing
};

}  // namespace sphdem
