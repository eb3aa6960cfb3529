#pragma once
// system/createParticlesDict -> particle sets. Regions are made in the order they are listed;
// each may carve the particles of earlier sets out of the space it occupies (a tank wall out of
// the water, a gate out of the water and the beads). See doc/createParticles.md for every entry.

#include "Generators.H"
#include "particleSet/ParticleSet.H"

#include <filesystem>
#include <string>
#include <vector>

namespace sphdem
{

template<int Dim>
class ParticleGenerator
{
public:
    struct RegionSummary
    {
        std::string region, set, kind;
        std::size_t created = 0, carved = 0;
        std::string detail;  // e.g. "3 wall layers", "packing fraction 0.85"
    };

    // `gravity` orients hydrostatic pressure and the order of grain packing; `supportRadius` (in
    // units of the spacing) sets the default number of wall layers.
    ParticleGenerator(const Dictionary& dict, const std::filesystem::path& caseDir, const Vector<Dim>& gravity,
                      double supportRatio);

    // Builds every region; throws FatalError (naming file, region and entry) on bad input before
    // anything is written.
    void generate();

    std::vector<ParticleSet<Dim>>& sets() { return sets_; }
    const std::vector<RegionSummary>& summary() const { return summary_; }
    double spacing() const { return spacing_; }

private:
    ParticleSet<Dim>& setFor(const std::string& name, ParticleKind kind, const Dictionary& region);
    void makeFluid(const Dictionary& region, const Shape<Dim>& shape, RegionSummary& s);
    void makeWall(const Dictionary& region, const Shape<Dim>& shape, RegionSummary& s,
                  std::function<double(const Vector<Dim>&)>& zone);
    void makeGrains(const Dictionary& region, const Shape<Dim>& shape, RegionSummary& s);
    void setGrainMotion(const Dictionary& region, ParticleSet<Dim>& set, std::size_t first, std::size_t n);
    void refuseOverlappingFluid() const;
    std::size_t carve(const Dictionary& region, const std::function<double(const Vector<Dim>&)>& zone,
                      const std::string& self);

    const Dictionary& dict_;
    std::filesystem::path caseDir_;
    Vector<Dim> gravity_;
    double supportRatio_;
    double spacing_ = 0;
    Vector<Dim> origin_;
    std::vector<ParticleSet<Dim>> sets_;
    std::vector<RegionSummary> summary_;
};

extern template class ParticleGenerator<2>;
extern template class ParticleGenerator<3>;

}  // namespace sphdem
