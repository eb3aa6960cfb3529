#pragma once
// system/decomposeParDict, in OpenFOAM's layout:
//     numberOfSubdomains 4;
//     method             rcb;             // rcb, rib or hsfc (Zoltan's geometric partitioners)
//     rcbCoeffs          { rectilinearBlocks no; }
//     imbalanceTolerance 1.05;            // largest subdomain weight / mean weight Zoltan accepts
//     maxImbalance       0.1;             // a run in parallel repartitions above (1 + this) x mean work
//     weights            { beads 1.5; }   // work per particle of a set, relative to water's
// Every set of a time is cut by the same subdomains (water, walls and grains that interact stay
// on one rank); the weights balance their work, not their counts. A set not named in `weights`
// weighs by its kind:
//   water 1;
//   grains 1: the gate collapse (7370 water, 7920 beads) spends about half its time on each
//             (DEM contacts, coupling exchange and porosity against the pressure solve,
//             assembly, search and the water's terms);
//   walls 0.1: a wall particle has no equation of its own; its pairs with water are the water's
//             work. Weighed as water, a tank's walls took a whole subdomain of four in the dam
//             break, which then held no water.

#include "methods/DecompositionMethod.H"
#include "particleSet/ParticleSet.H"

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sphdem
{

struct DecompositionSettings
{
    std::filesystem::path file;
    int subdomains = 1;
    std::string methodName;
    std::shared_ptr<const DecompositionMethod> method;
    double imbalanceTolerance = 1.05;
    // A run in parallel cuts its particles anew when the busiest process's work exceeds the mean
    // by more than this fraction (checked every DemSolver::sortInterval steps).
    double maxImbalance = 0.1;
    std::map<std::string, double> weights;  // by set name
    std::map<std::string, int> weightLines;

    // Reads <case>/system/decomposeParDict (or `dictFile`); errors name the file and entry.
    static DecompositionSettings read(const std::filesystem::path& dictFile);

    // The weight of a set's particles: its `weights` entry, or its kind's.
    double weight(const std::string& set, ParticleKind kind) const;
    // FatalError if `weights` names a set not in `setNames`.
    void checkWeights(const std::vector<std::string>& setNames, const std::string& timeDir) const;
};

}  // namespace sphdem
