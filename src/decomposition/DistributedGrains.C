#include "DistributedGrains.H"
#include "MpiReductions.H"
#include "particleSet/ParticleRecords.H"

#include <mpi.h>

#include <algorithm>
#include <cstring>
#include <iostream>
#include <map>
#include <numeric>

namespace sphdem
{

namespace
{

// Message tags of the exchanges (each uses its tag and the next).
enum Tag { grainTag = 7100, pairSpringTag = 7110, wallSpringTag = 7120, ghostTag = 7130, gatherTag = 7140 };

template<int Dim>
struct PairSpringRecord
{
    std::uint64_t key;
    Vector<Dim> spring;
};

template<int Dim>
struct WallSpringRecord
{
    label id;
    long wall, feature;
    Vector<Dim> spring;
};

// Items of a trivially copied type through an exchange.
template<class T>
std::vector<T> exchangeItems(const std::vector<T>& items, const std::vector<int>& to, int tag)
{
    ZoltanExchange plan(to, tag);
    std::vector<char> send(items.size() * sizeof(T)), received;
    if (!items.empty()) std::memcpy(send.data(), static_cast<const void*>(items.data()), send.size());
    plan.exchange(send, sizeof(T), received);
    std::vector<T> out(plan.received());
    if (!out.empty()) std::memcpy(static_cast<void*>(out.data()), received.data(), received.size());
    return out;
}

}  // namespace

template<int Dim>
DistributedGrains<Dim>::DistributedGrains(const DecompositionSettings& settings, std::size_t owned, double weight)
    : regions_(settings), weight_(weight), maxImbalance_(settings.maxImbalance), owned_(owned)
{
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

template<int Dim>
void DistributedGrains<Dim>::dropGhosts(ParticleSet<Dim>& grains) const
{
    for (const std::string& name : grains.fieldNames()) grains.fieldBase(name).resize(owned_);
}

template<int Dim>
void DistributedGrains<Dim>::remove(ParticleSet<Dim>& grains, const std::vector<char>& keep)
{
    dropGhosts(grains);
    grains.keep(std::vector<char>(keep.begin(), keep.begin() + long(owned_)));
    owned_ = grains.size();
    sources_.clear();
    plan_.reset();
    ghosts_ = 0;
}

template<int Dim>
void DistributedGrains<Dim>::migrate(ParticleSet<Dim>& grains, std::vector<char>& lost, typename GrainPairs<Dim>::Saved& springs,
                                     WallContactHistory<Dim>& walls, const std::vector<double>* work)
{
    dropGhosts(grains);
    lost.resize(owned_, 0);
    const auto& x = grains.position();
    partitionIfUnbalanced(x, work);
    std::vector<std::size_t> leaving;
    std::vector<int> to;
    std::vector<char> keep(owned_, 1);
    for (std::size_t i = 0; i < owned_; ++i)
    {
        const int owner = regions_.owner(x[i]);
        if (owner == rank_) continue;
        leaving.push_back(i);
        to.push_back(owner);
        keep[i] = 0;
    }
    const ParticleRecords<Dim> records(grains);
    std::vector<char> send, received, flags, flagsIn;
    records.pack(grains, leaving, send);
    ZoltanExchange plan(to, grainTag);
    plan.exchange(send, records.bytes(), received);
    for (std::size_t i : leaving) flags.push_back(lost[i]);
    plan.exchange(flags, 1, flagsIn);
    std::vector<label> leavingIds;
    for (std::size_t i : leaving) leavingIds.push_back(grains.id()[i]);
    grains.keep(keep);
    std::vector<char> flagged;
    for (std::size_t i = 0; i < owned_; ++i)
        if (keep[i]) flagged.push_back(lost[i]);
    const std::size_t before = grains.size();
    records.append(grains, received.data(), plan.received());
    std::vector<label> arrived(grains.id().begin() + long(before), grains.id().end());
    flagged.insert(flagged.end(), flagsIn.begin(), flagsIn.end());
    lost.swap(flagged);
    owned_ = grains.size();
    moveSprings(leavingIds, to, arrived, springs, walls);
}

template<int Dim>
void DistributedGrains<Dim>::partitionIfUnbalanced(const std::vector<Vector<Dim>>& x, const std::vector<double>* work)
{
    if (!regions_.partitioned())
    {
        regions_.partition(x, std::vector<double>(owned_, weight_));
        return;
    }
    if (!work) return;
    const double mine = std::accumulate(work->begin(), work->begin() + long(owned_), 0.0);
    const double busiest = max(mine), mean = sum(mine) / size_;
    if (busiest <= (1 + maxImbalance_) * mean) return;
    std::vector<double> weights(work->begin(), work->begin() + long(owned_));
    for (double& w : weights) w *= weight_;
    regions_.partition(x, weights);
    std::cout << "Repartitioned the grains: the busiest process had " << busiest / mean << " times the mean work (maxImbalance "
              << maxImbalance_ << ")\n";
}

template<int Dim>
void DistributedGrains<Dim>::moveSprings(const std::vector<label>& leaving, const std::vector<int>& to, const std::vector<label>& arrived,
                                         typename GrainPairs<Dim>::Saved& springs, WallContactHistory<Dim>& walls) const
{
    std::map<label, int> destination;
    for (std::size_t k = 0; k < leaving.size(); ++k) destination[leaving[k]] = to[k];
    const auto where = [&](label id) { const auto it = destination.find(id); return it == destination.end() ? -1 : it->second; };
    std::vector<PairSpringRecord<Dim>> pairs;
    std::vector<int> pairTo;
    for (std::size_t k = 0; k < springs.keys.size(); ++k)
    {
        const label a = label(springs.keys[k] >> 32), b = label(springs.keys[k] & 0xffffffffu);
        const int toA = where(a), toB = where(b);
        if (toA >= 0) pairs.push_back({springs.keys[k], springs.springs[k]}), pairTo.push_back(toA);
        if (toB >= 0 && toB != toA) pairs.push_back({springs.keys[k], springs.springs[k]}), pairTo.push_back(toB);
    }
    std::vector<WallSpringRecord<Dim>> wallSprings;
    std::vector<int> wallTo;
    for (std::size_t k = 0; k < walls.keys.size(); ++k)
    {
        const auto& [id, wall, feature] = walls.keys[k];
        if (const int t = where(id); t >= 0) wallSprings.push_back({id, wall, feature, walls.springs[k]}), wallTo.push_back(t);
    }
    const auto pairsIn = exchangeItems(pairs, pairTo, pairSpringTag);
    const auto wallsIn = exchangeItems(wallSprings, wallTo, wallSpringTag);
    // What the sender kept of an arriving grain is what it computed as its owner: it replaces ours.
    std::vector<label> newcomers(arrived);
    std::sort(newcomers.begin(), newcomers.end());
    const auto isNew = [&](label id) { return std::binary_search(newcomers.begin(), newcomers.end(), id); };
    std::map<std::uint64_t, Vector<Dim>> pairMap;
    for (std::size_t k = 0; k < springs.keys.size(); ++k)
        if (!isNew(label(springs.keys[k] >> 32)) && !isNew(label(springs.keys[k] & 0xffffffffu)))
            pairMap.emplace(springs.keys[k], springs.springs[k]);
    for (const auto& r : pairsIn) pairMap.emplace(r.key, r.spring);
    springs.keys.clear();
    springs.springs.clear();
    for (const auto& [key, spring] : pairMap) springs.keys.push_back(key), springs.springs.push_back(spring);
    std::map<typename WallContactHistory<Dim>::Key, Vector<Dim>> wallMap;
    for (std::size_t k = 0; k < walls.keys.size(); ++k)
        if (!isNew(std::get<0>(walls.keys[k]))) wallMap.emplace(walls.keys[k], walls.springs[k]);
    for (const auto& r : wallsIn) wallMap.emplace(typename WallContactHistory<Dim>::Key{r.id, int(r.wall), r.feature}, r.spring);
    walls.keys.clear();
    walls.springs.clear();
    for (const auto& [key, spring] : wallMap) walls.keys.push_back(key), walls.springs.push_back(spring);
}

template<int Dim>
void DistributedGrains<Dim>::attachGhosts(ParticleSet<Dim>& grains)
{
    dropGhosts(grains);
    const auto& x = grains.position();
    sources_.clear();
    std::vector<int> to, meets;
    const Vector<Dim> margin = Vector<Dim>::Constant(reach_);
    for (std::size_t i = 0; i < owned_; ++i)
    {
        regions_.owners(x[i] - margin, x[i] + margin, meets);
        for (int p : meets)
            if (p != rank_) sources_.push_back(i), to.push_back(p);
    }
    plan_ = std::make_unique<ZoltanExchange>(to, ghostTag);
    const ParticleRecords<Dim> records(grains);
    records.pack(grains, sources_, send_);
    plan_->exchange(send_, records.bytes(), receive_);
    ghosts_ = plan_->received();
    records.append(grains, receive_.data(), ghosts_);
}

template<int Dim>
void DistributedGrains<Dim>::updateGhosts(const std::vector<typename GrainHalo<Dim>::Array>& arrays)
{
    std::size_t bytes = 0;
    for (const auto& a : arrays) bytes += a.bytes;
    send_.resize(sources_.size() * bytes);
    for (std::size_t k = 0; k < sources_.size(); ++k)
    {
        char* out = send_.data() + k * bytes;
        for (const auto& a : arrays) std::memcpy(out, static_cast<const char*>(a.data) + sources_[k] * a.bytes, a.bytes), out += a.bytes;
    }
    plan_->exchange(send_, bytes, receive_);
    for (std::size_t g = 0; g < ghosts_; ++g)
    {
        const char* in = receive_.data() + g * bytes;
        for (const auto& a : arrays) std::memcpy(static_cast<char*>(a.data) + (owned_ + g) * a.bytes, in, a.bytes), in += a.bytes;
    }
}

template<int Dim>
double DistributedGrains<Dim>::min(double v) const
{
    return allReduce(v, MPI_DOUBLE, MPI_MIN);
}

template<int Dim>
double DistributedGrains<Dim>::max(double v) const
{
    return allReduce(v, MPI_DOUBLE, MPI_MAX);
}

template<int Dim>
double DistributedGrains<Dim>::sum(double v) const
{
    return allReduce(v, MPI_DOUBLE, MPI_SUM);
}

template<int Dim>
long DistributedGrains<Dim>::sum(long v) const
{
    return allReduce(v, MPI_LONG, MPI_SUM);
}

template<int Dim>
void DistributedGrains<Dim>::sum(std::vector<std::int64_t>& values) const
{
    MPI_Allreduce(MPI_IN_PLACE, values.data(), int(values.size()), MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
}

template<int Dim>
unsigned DistributedGrains<Dim>::anyOf(unsigned bits) const
{
    return allReduce(bits, MPI_UNSIGNED, MPI_BOR);
}

template<int Dim>
std::vector<std::string> DistributedGrains<Dim>::gatherOnMaster(const std::vector<std::string>& lines) const
{
    std::string joined;
    for (const std::string& l : lines) joined += l + '\n';
    int length = int(joined.size());
    std::vector<int> lengths(static_cast<std::size_t>(size_), 0), offsets(static_cast<std::size_t>(size_), 0);
    MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    for (int p = 1; p < size_; ++p) offsets[std::size_t(p)] = offsets[std::size_t(p - 1)] + lengths[std::size_t(p - 1)];
    std::string all(rank_ == 0 ? std::size_t(offsets.back() + lengths.back()) : 0, '\0');
    MPI_Gatherv(joined.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
    std::vector<std::string> out;
    for (std::size_t start = 0, end; (end = all.find('\n', start)) != std::string::npos; start = end + 1)
        out.push_back(all.substr(start, end - start));
    return out;
}

template<int Dim>
ParticleSet<Dim> DistributedGrains<Dim>::gatherOnMaster(const ParticleSet<Dim>& grains) const
{
    ParticleSet<Dim> all(grains);
    for (const std::string& name : all.fieldNames()) all.fieldBase(name).resize(0);
    std::vector<std::size_t> own(owned_);
    std::iota(own.begin(), own.end(), std::size_t(0));
    const ParticleRecords<Dim> records(grains);
    std::vector<char> send, received;
    records.pack(grains, own, send);
    ZoltanExchange plan(std::vector<int>(owned_, 0), gatherTag);
    plan.exchange(send, records.bytes(), received);
    records.append(all, received.data(), plan.received());
    std::vector<std::size_t> byId(all.size());
    std::iota(byId.begin(), byId.end(), std::size_t(0));
    std::sort(byId.begin(), byId.end(), [&](std::size_t a, std::size_t b) { return all.id()[a] < all.id()[b]; });
    all.reorder(byId);
    return all;
}

template class DistributedGrains<2>;
template class DistributedGrains<3>;

}  // namespace sphdem
