#include "CaseDecomposition.H"
#include "GhostLayer.H"
#include "ZoltanPartition.H"
#include "error/FatalError.H"

#include <algorithm>
#include <numeric>
#include <set>
#include <unordered_set>

namespace sphdem
{

namespace fs = std::filesystem;

namespace
{

const char* const contactHistory = "contactHistory";
const char* const solverState = "pressureSolverState";

// Every file of a set directory must be a field of the set, its setProperties, or one of the
// files this decomposition knows how to split or leave out.
template<int Dim>
void checkSetFiles(const ParticleSet<Dim>& set, const fs::path& setDir)
{
    const auto& fields = set.fieldNames();
    for (const auto& item : fs::directory_iterator(setDir))
    {
        const std::string name = item.path().filename().string();
        if (name == "setProperties" || name == contactHistory || name == solverState
            || std::find(fields.begin(), fields.end(), name) != fields.end())
            continue;
        throw FatalError(item.path().string(), 0, "is neither a field of set '" + set.name()
                                                      + "' nor a file decomposePar can split: remove it or keep the case whole");
    }
}

void copyUniform(const fs::path& fromTime, const fs::path& toTime)
{
    if (fs::exists(fromTime / "uniform")) fs::copy(fromTime / "uniform", toTime / "uniform", fs::copy_options::recursive);
}

// The positions of every set, one after another.
template<int Dim>
std::vector<Vector<Dim>> allPositions(const std::vector<ParticleSet<Dim>>& sets)
{
    std::vector<Vector<Dim>> x;
    for (const auto& set : sets) x.insert(x.end(), set.position().begin(), set.position().end());
    return x;
}

// The subdomain of every particle of every set, all sets cut together.
template<int Dim>
std::vector<std::vector<int>> assignSubdomains(const std::vector<ParticleSet<Dim>>& sets, const DecompositionSettings& s)
{
    std::vector<double> w;
    for (const auto& set : sets) w.insert(w.end(), set.size(), s.weight(set.name(), set.kind()));
    const std::vector<int> all = partitionPoints<Dim>(allPositions(sets), w, s);
    std::vector<std::vector<int>> parts;
    auto next = all.begin();
    for (const auto& set : sets)
    {
        parts.emplace_back(next, next + long(set.size()));
        next += long(set.size());
    }
    return parts;
}

// Subdomain p's piece of set s, with the contacts of its grains.
template<int Dim>
void writeSubdomainSet(const DecomposedTime<Dim>& time, std::size_t s, int p, const fs::path& setDir, StreamFormat format,
                       SubdomainSummary& summary, double weight)
{
    const ParticleSet<Dim>& set = time.sets[s];
    ParticleSet<Dim> piece(set);
    std::vector<char> mine(set.size());
    for (std::size_t i = 0; i < set.size(); ++i) mine[i] = time.subdomain[s][i] == p;
    piece.keep(mine);
    writeParticleSet(piece, setDir, time.timeName + "/" + set.name(), format);
    summary.particles[set.name()] = piece.size();
    summary.weight += weight * double(piece.size());
    if (!time.history[s]) return;
    const std::unordered_set<label> owned(piece.id().begin(), piece.id().end());
    time.history[s]->subset([&](label id) { return owned.count(id) > 0; }).write(setDir / contactHistory);
}

}  // namespace

fs::path processorDirectory(const fs::path& caseDir, int processor)
{
    return caseDir / ("processor" + std::to_string(processor));
}

int processorCount(const fs::path& caseDir)
{
    std::set<int> found;
    for (const auto& item : fs::directory_iterator(caseDir))
    {
        const std::string name = item.path().filename().string(), prefix = "processor";
        const std::string number = name.substr(std::min(name.size(), prefix.size()));
        if (item.is_directory() && name.rfind(prefix, 0) == 0 && !number.empty() && number.size() < 9
            && std::all_of(number.begin(), number.end(), [](char c) { return c >= '0' && c <= '9'; }))
            found.insert(std::stoi(number));
    }
    for (int p = 0; p < int(found.size()); ++p)
        if (!found.count(p))
            throw FatalError(processorDirectory(caseDir, p).string(), 0, "missing: the case has " + std::to_string(found.size())
                                                                             + " processor directories, but not numbered 0 to "
                                                                             + std::to_string(found.size() - 1));
    return int(found.size());
}

template<int Dim>
DecomposedTime<Dim> decomposeTime(const fs::path& caseDir, const std::string& timeName, const DecompositionSettings& settings)
{
    const fs::path source = caseDir / timeName;
    DecomposedTime<Dim> time;
    time.timeName = timeName;
    time.sets = readTimeDirectory<Dim>(source);
    std::vector<std::string> names;
    for (const auto& set : time.sets)
    {
        checkSetFiles(set, source / set.name());
        names.push_back(set.name());
        const fs::path file = source / set.name() / contactHistory;
        auto& history = time.history.emplace_back();
        if (!fs::exists(file)) continue;
        history = ContactHistoryFile<Dim>::read(file);
        history->orientByIds(set.id());  // the set as read: in its written order
    }
    settings.checkWeights(names, source.string());
    time.subdomain = assignSubdomains(time.sets, settings);
    time.range = interactionRange(caseDir, timeName, time.sets);
    std::vector<int> subdomain;
    for (const auto& part : time.subdomain) subdomain.insert(subdomain.end(), part.begin(), part.end());
    time.ghosts = ghostsPerSubdomain<Dim>(allPositions(time.sets), subdomain, settings.subdomains, time.range.widest());
    return time;
}

template<int Dim>
std::vector<SubdomainSummary> writeSubdomains(const fs::path& caseDir, const DecomposedTime<Dim>& time,
                                              const DecompositionSettings& settings, StreamFormat format)
{
    const fs::path source = caseDir / time.timeName;
    std::vector<SubdomainSummary> summary(std::size_t(settings.subdomains));
    for (int p = 0; p < settings.subdomains; ++p)
        writeTimeDirectory(processorDirectory(caseDir, p) / time.timeName, [&](const fs::path& tmp) {
            for (std::size_t s = 0; s < time.sets.size(); ++s)
                writeSubdomainSet(time, s, p, tmp / time.sets[s].name(), format, summary[std::size_t(p)],
                                  settings.weight(time.sets[s].name(), time.sets[s].kind()));
            copyUniform(source, tmp);
        });
    for (int p = 0; p < settings.subdomains; ++p) summary[std::size_t(p)].ghosts = time.ghosts[std::size_t(p)];
    return summary;
}

namespace
{

// The sets of every subdomain's time, each set's pieces appended in subdomain order.
template<int Dim>
std::vector<ParticleSet<Dim>> mergeSubdomains(const fs::path& caseDir, const std::string& timeName, int processors)
{
    std::vector<ParticleSet<Dim>> merged;
    for (int p = 0; p < processors; ++p)
    {
        const fs::path dir = processorDirectory(caseDir, p) / timeName;
        if (!fs::is_directory(dir))
            throw FatalError(dir.string(), 0, "missing: " + processorDirectory(caseDir, 0).string() + " has time " + timeName
                                                  + ", every subdomain must");
        std::vector<ParticleSet<Dim>> sets = readTimeDirectory<Dim>(dir);
        if (p == 0) merged = std::move(sets);
        else if (sets.size() != merged.size())
            throw FatalError(dir.string(), 0, "holds " + std::to_string(sets.size()) + " particle sets, "
                                                  + (processorDirectory(caseDir, 0) / timeName).string() + " holds "
                                                  + std::to_string(merged.size()));
        else
            for (std::size_t s = 0; s < sets.size(); ++s)
            {
                if (sets[s].name() != merged[s].name())
                    throw FatalError((dir / sets[s].name()).string(), 0,
                                     "is not in " + (processorDirectory(caseDir, 0) / timeName).string() + " (it has '" + merged[s].name() + "')");
                merged[s].append(sets[s], (dir / sets[s].name()).string());
            }
    }
    return merged;
}

// Orders a merged set by id; FatalError if two subdomains held the same particle.
template<int Dim>
void orderById(ParticleSet<Dim>& set, const fs::path& caseDir, const std::string& timeName)
{
    const auto& id = set.id();
    std::vector<std::size_t> order(set.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return id[a] < id[b]; });
    for (std::size_t k = 1; k < order.size(); ++k)
        if (id[order[k]] == id[order[k - 1]])
            throw FatalError((caseDir / "processor*" / timeName / set.name()).string(), 0,
                             "particle id " + std::to_string(id[order[k]]) + " is held by two subdomains (a damaged decomposition)");
    set.reorder(order);
}

template<int Dim>
void writeMergedHistory(const fs::path& caseDir, const std::string& timeName, int processors, const std::string& set,
                        const fs::path& setDir)
{
    ContactHistoryFile<Dim> history;
    bool any = false;
    for (int p = 0; p < processors; ++p)
    {
        const fs::path file = processorDirectory(caseDir, p) / timeName / set / contactHistory;
        if (!fs::exists(file)) continue;
        const auto piece = ContactHistoryFile<Dim>::read(file);
        if (!piece.lowerIdFirst)
            throw FatalError(file.string(), 0, "has no entry 'pairSprings' (written by an older decomposePar): decompose the case again");
        history.merge(piece);
        any = true;
    }
    if (any) history.write(setDir / contactHistory);
}

}  // namespace

template<int Dim>
std::map<std::string, std::size_t> reconstructTime(const fs::path& caseDir, const std::string& timeName, int processors,
                                                   StreamFormat format)
{
    std::vector<ParticleSet<Dim>> sets = mergeSubdomains<Dim>(caseDir, timeName, processors);
    std::map<std::string, std::size_t> counts;
    for (auto& set : sets)
    {
        orderById(set, caseDir, timeName);
        counts[set.name()] = set.size();
    }
    writeTimeDirectory(caseDir / timeName, [&](const fs::path& tmp) {
        for (const auto& set : sets)
        {
            writeParticleSet(set, tmp / set.name(), timeName + "/" + set.name(), format);
            writeMergedHistory<Dim>(caseDir, timeName, processors, set.name(), tmp / set.name());
        }
        copyUniform(processorDirectory(caseDir, 0) / timeName, tmp);
    });
    return counts;
}

template DecomposedTime<2> decomposeTime<2>(const fs::path&, const std::string&, const DecompositionSettings&);
template DecomposedTime<3> decomposeTime<3>(const fs::path&, const std::string&, const DecompositionSettings&);
template std::vector<SubdomainSummary> writeSubdomains<2>(const fs::path&, const DecomposedTime<2>&, const DecompositionSettings&, StreamFormat);
template std::vector<SubdomainSummary> writeSubdomains<3>(const fs::path&, const DecomposedTime<3>&, const DecompositionSettings&, StreamFormat);
template std::map<std::string, std::size_t> reconstructTime<2>(const fs::path&, const std::string&, int, StreamFormat);
template std::map<std::string, std::size_t> reconstructTime<3>(const fs::path&, const std::string&, int, StreamFormat);

}  // namespace sphdem
