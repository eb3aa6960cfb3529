#include "ParticleGenerator.H"
#include "particleSet/GrainVolume.H"
#include "neighbours/CellList.H"
#include "neighbours/PairList.H"
#include "error/FatalError.H"
#include "runTimeSelection/RunTimeSelection.H"
#include "primitives/NumberText.H"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <type_traits>
#include <sstream>

namespace sphdem
{

namespace fs = std::filesystem;

namespace
{
const auto positive = [](double v) { return v > 0; };

// Diameter sampler from "diameter d;" or "distribution { type uniform|normal|logNormal; ... }".
std::function<double(std::mt19937_64&)> readDiameters(const Dictionary& region, double& maxDiameter, double& meanDiameter)
{
    if (!region.found("distribution"))
    {
        const double d = region.getChecked<double>("diameter", positive, "a grain diameter > 0 (in metres)");
        maxDiameter = meanDiameter = d;
        return [d](std::mt19937_64&) { return d; };
    }
    const Dictionary& dist = region.subDict("distribution");
    enum class Type { uniform, normal, logNormal };
    const Type type = selectNamed<Type>(dist, "type", {{"uniform", Type::uniform}, {"normal", Type::normal}, {"logNormal", Type::logNormal}},
                                        "distribution");
    if (type == Type::uniform)
    {
        const double lo = dist.getChecked<double>("min", positive, "a diameter > 0");
        const double hi = dist.getChecked<double>("max", [lo](double v) { return v >= lo; }, "max >= min");
        maxDiameter = hi;
        meanDiameter = 0.5 * (lo + hi);
        return [lo, hi](std::mt19937_64& rng) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    }
    // Normal in d, or normal in ln d (logNormal, "median" and "sigma" of ln d), truncated to [min, max].
    const bool logNormal = type == Type::logNormal;
    const double centre = logNormal ? dist.getChecked<double>("median", positive, "a median diameter > 0")
                                    : dist.getChecked<double>("mean", positive, "a mean diameter > 0");
    const double spread = logNormal ? dist.getChecked<double>("sigma", positive, "a standard deviation of ln d > 0")
                                    : dist.getChecked<double>("standardDeviation", positive, "a standard deviation > 0");
    const double lo = dist.getCheckedOrDefault<double>("min", logNormal ? centre * std::exp(-3 * spread) : std::max(centre - 3 * spread, 1e-3 * centre),
                                                      positive, "a diameter > 0");
    const double hi = dist.getCheckedOrDefault<double>("max", logNormal ? centre * std::exp(3 * spread) : centre + 3 * spread,
                                                      [lo](double v) { return v > lo; }, "max > min");
    maxDiameter = hi;
    meanDiameter = centre;
    return [=](std::mt19937_64& rng) {
        std::normal_distribution<double> n(logNormal ? std::log(centre) : centre, spread);
        for (int tries = 0; tries < 1000; ++tries)
        {
            const double d = logNormal ? std::exp(n(rng)) : n(rng);
            if (d >= lo && d <= hi) return d;
        }
        return centre;
    };
}

const char* faceNames[] = {"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"};

// "volume 0.0995 of the region's 0.1033 (-3.7%)", and a warning above 1%: a region whose faces
// lie between the lattice's planes is rounded to them, and the water made is not the water asked
// for (a 0.2945 x 0.3533 m reservoir at 10 mm: -3.7%).
std::string volumeAgainstRegion(double made, double asked, const std::string& name, const Dictionary& region)
{
    std::ostringstream volume;
    volume << "volume " << made;
    if (!(asked > 0)) return volume.str();
    std::ostringstream change;
    const double percent = 100 * (made / asked - 1);
    change << std::showpos << std::fixed << std::setprecision(1) << percent << '%';
    std::ostringstream against;
    against << made << " where the region has " << asked << " (" << change.str() << ")";
    if (std::abs(percent) > 1)
        warning(region.file() + ": region '" + name + "': its lattice holds a volume of " + against.str()
                + ": the region's faces fall between the lattice's planes (origin + k spacing); move them onto the planes,"
                  " or the lattice with 'origin'");
    volume << " of the region's " << asked << " (" << change.str() << ")";
    return volume.str();
}

}  // namespace

template<int Dim>
ParticleGenerator<Dim>::ParticleGenerator(const Dictionary& dict, const fs::path& caseDir, const Vector<Dim>& gravity,
                                          double supportRatio)
    : dict_(dict), caseDir_(caseDir), gravity_(gravity), supportRatio_(supportRatio)
{
    spacing_ = dict.getChecked<double>("spacing", positive, "a particle spacing > 0 (in metres)");
    origin_ = dict.getOrDefault<Vector<Dim>>("origin", Vector<Dim>::Zero());
}

template<int Dim>
ParticleSet<Dim>& ParticleGenerator<Dim>::setFor(const std::string& name, ParticleKind kind, const Dictionary& region)
{
    for (ParticleSet<Dim>& s : sets_)
    {
        if (s.name() != name) continue;
        if (s.kind() != kind)
            throw FatalError(region.file(), region.find("set") ? region.find("set")->line : region.line(),
                             region.where("set") + ": set '" + name + "' holds " + kindName(s.kind())
                                 + " particles; a " + kindName(kind) + " region needs a set of its own");
        return s;
    }
    sets_.emplace_back(name, kind);
    ParticleSet<Dim>& s = sets_.back();
    s.setSpacing(spacing_);
    s.template addField<Vector<Dim>>("U");
    if (kind == ParticleKind::grain)
    {
        s.template addField<scalar>("d");
        s.template addField<scalar>("mass");
    }
    else
    {
        s.template addField<scalar>("p");
        s.template addField<scalar>("rho");
        s.template addField<scalar>("mass");
    }
    if (kind == ParticleKind::wall)
    {
        s.template addField<Vector<Dim>>("wallNormal");
        s.template addField<scalar>("wallDistance");
    }
    return s;
}

template<int Dim>
void ParticleGenerator<Dim>::generate()
{
    const Dictionary& regions = dict_.subDict("regions");
    if (regions.entries().empty()) throw FatalError(regions.file(), regions.line(), "'regions' lists no region");
    for (const Entry& e : regions.entries())
    {
        if (!e.isDict())
            throw FatalError(e.file, e.line, regions.where(e.keyword()) + ": expected a region sub-dictionary");
        const Dictionary& region = e.dict();
        RegionSummary s;
        s.region = e.keyword();
        s.set = region.getOrDefault<std::string>("set", e.keyword());
        const Entry* kindEntry = region.find("kind");
        if (!kindEntry) throw FatalError(region.file(), region.line(), region.where("kind") + " is missing (fluid, wall or grain)");
        const ParticleKind kind = kindFromName(region.get<std::string>("kind"), kindEntry->file, kindEntry->line);
        s.kind = kindName(kind);
        // A misspelt optional entry would be ignored and change the particles made: refused,
        // naming the entry meant (other unknown entries are warned about).
        std::vector<std::string> known{"kind", "set", "geometry", "carve"};
        const std::vector<std::string> own = kind == ParticleKind::fluid ? std::vector<std::string>{"lattice", "density", "hydrostatic", "velocity"}
                                             : kind == ParticleKind::wall ? std::vector<std::string>{"side", "layers", "density", "open"}
                                             : std::vector<std::string>{"diameter", "distribution", "packing", "pitch", "count", "seed", "density", "fixed",
                                                                          "velocity", "angularVelocity"};
        known.insert(known.end(), own.begin(), own.end());
        region.refuseMisspeltKeys(known);
        const auto shape = readShape<Dim>(region.subDict("geometry"), caseDir_);
        const Shape<Dim>* shapePtr = shape.get();
        // Where this region's particles are (negative inside): what it carves from earlier sets.
        std::function<double(const Vector<Dim>&)> zone = [shapePtr](const Vector<Dim>& x) { return shapePtr->signedDistance(x); };
        if (kind == ParticleKind::fluid) makeFluid(region, *shape, s);
        else if (kind == ParticleKind::wall) makeWall(region, *shape, s, zone);
        else makeGrains(region, *shape, s);
        s.carved = carve(region, zone, s.set);
        summary_.push_back(s);
    }
    refuseOverlappingFluid();
}

template<int Dim>
void ParticleGenerator<Dim>::refuseOverlappingFluid() const
{
    // Two fluid regions over one place put two particles at (or next to) each point there: the
    // pressure can never part them. On one lattice neighbours are a spacing apart; closer than
    // half of one is an overlap.
    const Dictionary& regions = dict_.subDict("regions");
    for (const ParticleSet<Dim>& set : sets_)
    {
        if (set.kind() != ParticleKind::fluid || set.size() < 2) continue;
        const auto& x = set.position();
        Domain<Dim> domain;
        domain.lower = domain.upper = x[0];
        for (const auto& p : x) domain.lower = domain.lower.cwiseMin(p), domain.upper = domain.upper.cwiseMax(p);
        domain.upper.array() += spacing_;
        CellList<Dim> cells;
        cells.build(x, 0.5 * spacing_, domain);
        PairList pairs;
        buildPairList(x, x, cells, 0.5 * spacing_, true, pairs);
        if (pairs.nPairs() == 0) continue;
        std::string names, last;
        for (const RegionSummary& s : summary_)
            if (s.set == set.name() && s.kind == kindName(ParticleKind::fluid)) names += (names.empty() ? "'" : ", '") + s.region + "'", last = s.region;
        std::size_t i = 0;
        while (pairs.begin(i) == pairs.end(i)) ++i;
        std::ostringstream os;
        os << "the fluid regions " << names << " of set '" << set.name() << "' overlap: " << pairs.nPairs() / 2
           << " pair(s) of particles closer than half a spacing, the first at (" << x[i].transpose()
           << "): make their shapes meet without overlapping";
        throw FatalError(regions.file(), regions.find(last)->line, os.str());
    }
}

template<int Dim>
void ParticleGenerator<Dim>::makeFluid(const Dictionary& region, const Shape<Dim>& shape, RegionSummary& s)
{
    const LatticeType lattice = selectNamedOrDefault<LatticeType>(region, "lattice",
        {{"square", LatticeType::square}, {"hexagonal", LatticeType::hexagonal}}, "lattice", LatticeType::square);
    if (lattice == LatticeType::hexagonal && Dim == 3)
        throw FatalError(region.file(), region.find("lattice")->line, region.where("lattice") + ": hexagonal fluid lattices are 2D only");
    const double rho = region.getChecked<double>("density", positive, "a density > 0 (kg/m^3)");
    const auto points = fillShape(shape, spacing_, origin_, lattice);
    if (points.empty())
        throw FatalError(region.file(), region.line(), "region '" + s.region + "' holds no lattice point at spacing " + numberText(spacing_));
    ParticleSet<Dim>& set = setFor(s.set, ParticleKind::fluid, region);
    const std::size_t first = set.append(points.size());
    const double mass = rho * latticeCellVolume<Dim>(spacing_, lattice);
    // The spacing the solver's kernel sums assume is that of a square lattice of the same particle
    // volume (0.93 s for a hexagonal one); a set made on two lattices leaves it to the solver.
    const double equivalent = std::pow(latticeCellVolume<Dim>(spacing_, lattice), 1.0 / Dim);
    set.setSpacing(first == 0 || set.spacing() == equivalent ? equivalent : 0.0);
    double level = 0;
    const bool hydrostatic = region.found("hydrostatic");
    const double g = gravity_.norm();
    const Vector<Dim> up = g > 0 ? Vector<Dim>(-gravity_ / g) : Vector<Dim>::Zero();
    if (hydrostatic)
    {
        const Dictionary& h = region.subDict("hydrostatic");
        level = h.get<double>("freeSurface");
        if (g == 0) throw FatalError(h.file(), h.line(), region.where("hydrostatic") + ": needs gravity (constant/g)");
    }
    // A start in motion (a channel's flow, an inflow's first water); still water otherwise.
    const Vector<Dim> velocity = region.getOrDefault<Vector<Dim>>("velocity", Vector<Dim>::Zero());
    for (std::size_t i = 0; i < points.size(); ++i)
    {
        set.position()[first + i] = points[i];
        set.template field<Vector<Dim>>("U")[first + i] = velocity;
        set.template field<scalar>("mass")[first + i] = mass;
        set.template field<scalar>("rho")[first + i] = rho;
        if (hydrostatic) set.template field<scalar>("p")[first + i] = std::max(0.0, rho * g * (level - points[i].dot(up)));
    }
    s.created = points.size();
    const double made = double(points.size()) * latticeCellVolume<Dim>(spacing_, lattice);
    s.detail = std::string(lattice == LatticeType::square ? "square" : "hexagonal") + " lattice, "
               + volumeAgainstRegion(made, sampledVolume(shape, spacing_), s.region, region);
}

template<int Dim>
void ParticleGenerator<Dim>::makeWall(const Dictionary& region, const Shape<Dim>& shape, RegionSummary& s,
                                      std::function<double(const Vector<Dim>&)>& zone)
{
    const WallSide side = selectNamedOrDefault<WallSide>(region, "side", {{"outside", WallSide::outside}, {"inside", WallSide::inside}},
                                                         "side", WallSide::outside);
    const long defaultLayers = long(std::ceil(supportRatio_ - 1e-9));
    const long layers = region.getCheckedOrDefault<label>("layers", defaultLayers, [](label n) { return n >= 1; }, "a layer count >= 1");
    if (layers < defaultLayers)
        warning(region.file() + ": region '" + s.region + "': " + std::to_string(layers) + " wall layers are fewer than the "
                + std::to_string(defaultLayers) + " the kernel support needs");
    const double thickness = double(layers) * spacing_;
    const double rho = region.getCheckedOrDefault<double>("density", 1000.0, positive, "a density > 0 (kg/m^3)");

    // "open (yMax)": faces of a box tank that get no wall (the top of an open tank).
    std::function<bool(const Vector<Dim>&)> keep;
    if (region.found("open"))
    {
        const Dictionary& g = region.subDict("geometry");
        if (g.get<std::string>("type") != "box")
            throw FatalError(region.file(), region.find("open")->line, region.where("open") + ": open faces need a box geometry");
        const Vector<Dim> lo = g.get<Vector<Dim>>("min"), hi = g.get<Vector<Dim>>("max");
        std::vector<std::pair<int, bool>> open;  // direction, upper face
        for (const std::string& face : region.get<std::vector<std::string>>("open"))
        {
            int index = -1;
            for (int f = 0; f < 2 * Dim; ++f)
                if (face == faceNames[f]) index = f;
            if (index < 0)
            {
                std::vector<std::string> valid(faceNames, faceNames + 2 * Dim);
                unknownSelection("face", face, valid, region.file(), region.find("open")->line, region.where("open"));
            }
            open.emplace_back(index / 2, index % 2 == 1);
        }
        keep = [open, lo, hi](const Vector<Dim>& x) {
            for (const auto& [k, upper] : open)
                if (upper ? x[k] > hi[k] : x[k] < lo[k]) return false;
            return true;
        };
    }
    const WallPoints<Dim> w = wallLayers(shape, side, thickness, spacing_, origin_, keep);
    if (w.position.empty()) throw FatalError(region.file(), region.line(), "region '" + s.region + "' produced no wall particle");
    ParticleSet<Dim>& set = setFor(s.set, ParticleKind::wall, region);
    const std::size_t first = set.append(w.position.size());
    for (std::size_t i = 0; i < w.position.size(); ++i)
    {
        set.position()[first + i] = w.position[i];
        set.template field<Vector<Dim>>("wallNormal")[first + i] = w.normal[i];
        set.template field<scalar>("wallDistance")[first + i] = w.distance[i];
        set.template field<scalar>("mass")[first + i] = rho * std::pow(spacing_, Dim);
        set.template field<scalar>("rho")[first + i] = rho;
    }
    s.created = w.position.size();
    s.detail = std::to_string(layers) + " wall layers on the " + (side == WallSide::outside ? "outside" : "inside");
    const Shape<Dim>* shapePtr = &shape;
    // A container's walls occupy the band outside the shape; a solid's walls its inside.
    if (side == WallSide::outside)
        zone = [shapePtr, thickness](const Vector<Dim>& x) {
            const double d = shapePtr->signedDistance(x);
            return std::max(-d, d - thickness);
        };
}

template<int Dim>
void ParticleGenerator<Dim>::makeGrains(const Dictionary& region, const Shape<Dim>& shape, RegionSummary& s)
{
    double maxD = 0, meanD = 0;
    const auto diameter = readDiameters(region, maxD, meanD);
    const GrainPacking packing = selectNamedOrDefault<GrainPacking>(region, "packing",
        {{"hexagonal", GrainPacking::hexagonal}, {"random", GrainPacking::random}}, "packing", GrainPacking::hexagonal);
    // A close-packed lattice is denser than a poured bed in 3D (FCC: eps = 0.26 against about
    // 0.38 for glass beads); a pitch above 1 spaces its sites to a bed's porosity.
    const double pitch = region.getCheckedOrDefault<double>("pitch", 1.0, [](double p) { return p >= 1 && p <= 3; },
                                                            "a lattice pitch in [1, 3] grain diameters (hexagonal packing)");
    if (packing != GrainPacking::hexagonal && region.found("pitch"))
        throw FatalError(region.file(), region.find("pitch")->line, region.where("pitch") + ": pitch applies to packing hexagonal only");
    const long count = region.getCheckedOrDefault<label>("count", 0, [](label n) { return n >= 0; }, "a grain count >= 0 (0: as many as fit)");
    const unsigned seed = unsigned(region.getOrDefault<label>("seed", 1));
    const double rho = region.getChecked<double>("density", positive, "a grain density > 0 (kg/m^3)");
    const double g = gravity_.norm();
    Vector<Dim> up = Vector<Dim>::Zero();
    up[Dim - 1] = 1;
    if (g > 0) up = -gravity_ / g;
    GrainPoints<Dim> grains;
    try
    {
        grains = packGrains(shape, packing, maxD, diameter, count, seed, up, pitch);
    }
    catch (const FatalError& e)
    {
        throw FatalError(region.file(), region.line(), "region '" + s.region + "': " + e.message());
    }
    ParticleSet<Dim>& set = setFor(s.set, ParticleKind::grain, region);
    const std::size_t first = set.append(grains.position.size());
    double solid = 0;
    for (std::size_t i = 0; i < grains.position.size(); ++i)
    {
        const double d = grains.diameter[i];
        set.position()[first + i] = grains.position[i];
        set.template field<scalar>("d")[first + i] = d;
        // Grains are spheres also in 2D (slab spheres one diameter thick): the sphere's mass.
        set.template field<scalar>("mass")[first + i] = rho * sphereVolume(d);
        solid += solidVolume<Dim>(d);
    }
    setGrainMotion(region, set, first, grains.position.size());
    // Stones held in place (a rubble mound): the DEM keeps them still, the water still sees them.
    const bool fixed = region.getOrDefault<bool>("fixed", false);
    if (fixed || set.hasField("fixed"))
    {
        auto& held = set.template addField<label>("fixed", 0);
        for (std::size_t i = 0; i < grains.position.size(); ++i) held[first + i] = fixed ? 1 : 0;
    }
    s.created = grains.position.size();
    const BoundBox<Dim> b = shape.bounds();
    std::ostringstream os;
    os << (packing == GrainPacking::hexagonal ? "hexagonal" : "random") << " pack, mean d " << meanD << ", solid "
       << (Dim == 2 ? "volume per unit depth " : "volume ") << solid << (fixed ? ", fixed" : "");
    s.detail = os.str();
    (void)b;
}

template<int Dim>
void ParticleGenerator<Dim>::setGrainMotion(const Dictionary& region, ParticleSet<Dim>& set, std::size_t first, std::size_t n)
{
    // A start in motion (grains thrown at a wall, a spinning bead): U and the DEM's omega, a
    // scalar about z in 2D (counter-clockwise positive) and a vector in 3D.
    using GrainSpin = std::conditional_t<Dim == 2, scalar, Vector3>;
    const Vector<Dim> velocity = region.getOrDefault<Vector<Dim>>("velocity", Vector<Dim>::Zero());
    auto& U = set.template field<Vector<Dim>>("U");
    for (std::size_t i = first; i < first + n; ++i) U[i] = velocity;
    if (!region.found("angularVelocity") && !set.hasField("omega")) return;
    const GrainSpin zero = zeroValue<GrainSpin>();
    const GrainSpin spin = region.getOrDefault<GrainSpin>("angularVelocity", zero);
    auto& omega = set.template addField<GrainSpin>("omega", zero);
    for (std::size_t i = first; i < first + n; ++i) omega[i] = spin;
}

template<int Dim>
std::size_t ParticleGenerator<Dim>::carve(const Dictionary& region, const std::function<double(const Vector<Dim>&)>& zone,
                                          const std::string& self)
{
    // Default: walls carve every earlier set; fluid and grains carve nothing (water flows through grains).
    std::vector<std::string> targets;
    const bool isWall = region.get<std::string>("kind") == "wall";
    if (region.found("carve"))
    {
        const Token& first = region.find("carve")->tokens().front();
        if (first.type == Token::Type::Word && (first.text == "none" || first.text == "all"))
        {
            if (first.text == "all")
                for (const auto& s : sets_) targets.push_back(s.name());
        }
        else targets = region.get<std::vector<std::string>>("carve");
        for (const std::string& t : targets)
            if (std::none_of(sets_.begin(), sets_.end(), [&](const ParticleSet<Dim>& s) { return s.name() == t; }))
            {
                std::vector<std::string> names;
                for (const auto& s : sets_) names.push_back(s.name());
                unknownSelection("set", t, names, region.file(), region.find("carve")->line, region.where("carve"));
            }
    }
    else if (isWall)
        for (const auto& s : sets_) targets.push_back(s.name());
    std::size_t removed = 0;
    for (ParticleSet<Dim>& set : sets_)
    {
        if (set.name() == self || std::find(targets.begin(), targets.end(), set.name()) == targets.end()) continue;
        std::vector<char> keep(set.size(), 1);
        const bool grains = set.kind() == ParticleKind::grain;
        for (std::size_t i = 0; i < set.size(); ++i)
        {
            const double reach = grains ? 0.5 * set.template field<scalar>("d")[i] : 0.0;
            if (zone(set.position()[i]) < reach) keep[i] = 0, ++removed;
        }
        set.keep(keep);
    }
    return removed;
}

template class ParticleGenerator<2>;
template class ParticleGenerator<3>;

}  // namespace sphdem
