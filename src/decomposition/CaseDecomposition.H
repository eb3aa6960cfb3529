#pragma once
// A case's time directory cut into the subdomains of system/decomposeParDict, written as
// OpenFOAM's decomposePar writes them: processor<N>/<time>/<set>/ with the particles the
// subdomain owns, each set's contact history with the pairs of its grains, and uniform/; and
// merged back (reconstructPar) with the particles of every set ordered by id.
//
// Only what a subdomain can use is carried over: pressureSolverState (one process's multigrid
// hierarchy, written at an unscheduled stop) is left out, so a run from a decomposed time builds
// its hierarchy afresh. Any other file in a set directory stops the decomposition with its name,
// rather than be lost.

#include "DecompositionSettings.H"
#include "InteractionRange.H"
#include "io/NativeFieldIO.H"
#include "solver/ContactHistoryFile.H"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sphdem
{

std::filesystem::path processorDirectory(const std::filesystem::path& caseDir, int processor);
// The number of processor<N> directories (0 when the case is not decomposed); FatalError when
// they are not numbered 0 .. N-1.
int processorCount(const std::filesystem::path& caseDir);

// What each subdomain received.
struct SubdomainSummary
{
    std::map<std::string, std::size_t> particles;  // by set
    double weight = 0;
    std::size_t ghosts = 0;  // particles of other subdomains within the interaction range
};

// A time read, checked and cut, before anything is written.
template<int Dim>
struct DecomposedTime
{
    std::string timeName;
    std::vector<ParticleSet<Dim>> sets;
    std::vector<std::vector<int>> subdomain;  // of each particle of each set
    std::vector<std::optional<ContactHistoryFile<Dim>>> history;  // of each set that has one
    InteractionRange range;
    std::vector<std::size_t> ghosts;  // of each subdomain, within range.widest()
};

// Reads <case>/<time> and cuts it; FatalError (naming the file) for what it cannot carry over.
template<int Dim>
DecomposedTime<Dim> decomposeTime(const std::filesystem::path& caseDir, const std::string& timeName,
                                  const DecompositionSettings& settings);

// Writes processor<N>/<time> of every subdomain, each atomically.
template<int Dim>
std::vector<SubdomainSummary> writeSubdomains(const std::filesystem::path& caseDir, const DecomposedTime<Dim>& time,
                                              const DecompositionSettings& settings, StreamFormat format);

// Merges processor<N>/<time> of `processors` subdomains into <time>; returns the particles by set.
// FatalError, with nothing written, when a subdomain lacks the time or a set, or an id is twice.
template<int Dim>
std::map<std::string, std::size_t> reconstructTime(const std::filesystem::path& caseDir, const std::string& timeName,
                                                   int processors, StreamFormat format);

extern template DecomposedTime<2> decomposeTime<2>(const std::filesystem::path&, const std::string&, const DecompositionSettings&);
extern template DecomposedTime<3> decomposeTime<3>(const std::filesystem::path&, const std::string&, const DecompositionSettings&);
extern template std::vector<SubdomainSummary> writeSubdomains<2>(const std::filesystem::path&, const DecomposedTime<2>&, const DecompositionSettings&, StreamFormat);
extern template std::vector<SubdomainSummary> writeSubdomains<3>(const std::filesystem::path&, const DecomposedTime<3>&, const DecompositionSettings&, StreamFormat);
extern template std::map<std::string, std::size_t> reconstructTime<2>(const std::filesystem::path&, const std::string&, int, StreamFormat);
extern template std::map<std::string, std::size_t> reconstructTime<3>(const std::filesystem::path&, const std::string&, int, StreamFormat);

}  // namespace sphdem
