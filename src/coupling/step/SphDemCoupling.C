#include "SphDemCoupling.H"

#include "error/FatalError.H"

#include <algorithm>
#include <sstream>

namespace sphdem
{

namespace fs = std::filesystem;

namespace
{
// h_c = couplingLength times the largest grain diameter.
template<int Dim>
double couplingLengthOf(const CouplingSettings& s, const ParticleSet<Dim>& grains, const fs::path& caseDir)
{
    const auto& d = grains.template field<scalar>("d");
    const double largest = d.empty() ? 0.0 : *std::max_element(d.begin(), d.end());
    if (!(largest > 0))
        throw FatalError((caseDir / "constant" / "couplingProperties").string(), 0,
                         "grain set '" + grains.name() + "' holds no grain of positive diameter: the coupling length "
                         "(couplingLength times the largest diameter) needs one");
    return s.couplingLengthRatio * largest;
}

std::unique_ptr<DragModel> readDrag(const fs::path& caseDir, const CouplingSettings& s, double rho, double nu)
{
    const fs::path porosityFile = caseDir / "constant" / "porosityProperties";
    const Dictionary porosity = fs::exists(porosityFile) ? Dictionary::read(porosityFile) : Dictionary();
    return DragModel::New(s.dict, fs::exists(porosityFile) ? &porosity : nullptr, rho, nu);
}

template<int Dim>
PressureForces<Dim> pressureForces(const CouplingSettings& s, const Vector<Dim>& gravity, const Vector<Dim>& meanGradient)
{
    PressureForces<Dim> f;
    f.meanPressureGradient = meanGradient;
    f.pressureGradient = s.pressureGradientForce;
    f.buoyancy = s.archimedesBuoyancy;
    f.gravity = gravity;
    return f;
}
}  // namespace

template<int Dim>
SphDemCoupling<Dim>::SphDemCoupling(const fs::path& caseDir, const ParticleSet<Dim>& grains, double rho, double nu,
                                    const Vector<Dim>& gravity, PhaseTimers& timers, const Vector<Dim>& meanPressureGradient)
    : settings_(CouplingSettings::read(caseDir)), rho_(rho), drag_(readDrag(caseDir, settings_, rho, nu)),
      porosity_(couplingLengthOf<Dim>(settings_, grains, caseDir), settings_.minPorosity),
      exchange_(porosity_.couplingLength(), *drag_, rho, pressureForces<Dim>(settings_, gravity, meanPressureGradient)), timers_(timers),
      tPorosity_(timers.phase("porosity")), tExchange_(timers.phase("coupling exchange"))
{}

template<int Dim>
std::size_t SphDemCoupling<Dim>::fillPores(ParticleSet<Dim>& water, const ParticleSet<Dim>& grains)
{
    auto& eps = water.template addField<scalar>("porosity", 1.0);
    porosity_.fromLattice(water, grains, rho_, eps);
    auto& m = water.template field<scalar>("mass");
    std::size_t inside = 0, atFloor = 0;
    for (std::size_t a = 0; a < water.size(); ++a)
    {
        m[a] *= eps[a];  // the pore water of its lattice mass rho0 V0 (poreWaterMass, rounded as eps (rho0 V0))
        if (eps[a] < 1) ++inside;
        if (eps[a] <= settings_.minPorosity) ++atFloor;
    }
    // A floor above the bed's own porosity would clamp the whole bed (its drag and volumes wrong
    // everywhere), not only drained pores.
    if (atFloor > inside / 10)
    {
        const Entry* e = settings_.dict.find("minPorosity");
        std::ostringstream os;
        os << "the porosity floor minPorosity " << settings_.minPorosity << " lies above the grains' porosity: " << atFloor
           << " of the " << inside << " water particles in the bed start at the floor. Set minPorosity just below the bed's porosity"
           << " (a close-packed FCC bed has 0.26; createParticlesDict's pitch loosens a hexagonal pack)";
        throw FatalError(settings_.dict.file(), e ? e->line : 0, os.str());
    }
    return inside;
}

template<int Dim>
void SphDemCoupling<Dim>::advance(ParticleSet<Dim>& water, DemSolver<Dim>& dem, double dt)
{
    const ParticleSet<Dim>& grains = dem.grains();
    if (settings_.twoWay)
    {
        PhaseTimers::Scope s(timers_, tPorosity_);
        auto& eps = water.template field<scalar>("porosity");
        porosity_.compute(water, grains, rho_, eps, &porosityRate_);
        porous_.porosity = &eps;
        minPorosity_ = eps.empty() ? 1.0 : *std::min_element(eps.begin(), eps.end());
        atFloor_ = atPorosityFloor(water, settings_.minPorosity);
    }
    {
        PhaseTimers::Scope s(timers_, tExchange_);
        // Two-way, the porosity's pairs (at these positions, within the same h_c) hold the grains'.
        exchange_.interpolate(water, grains, loads_, settings_.twoWay ? &porosity_.pairs() : nullptr);
    }
    dem.advance(dt, &loads_);
    {
        PhaseTimers::Scope s(timers_, tExchange_);
        acceleration_.assign(water.size(), Vector<Dim>::Zero());
        if (settings_.twoWay) dragRate_ = exchange_.spreadReaction(water, loads_, acceleration_);
        const auto& wetted = exchange_.wettedFraction();
        nWetted_ = std::size_t(std::count_if(wetted.begin(), wetted.end(), [](double t) { return t > 0; }));
        nGrains_ = wetted.size();
    }
    dem.removeLostGrains();  // after the loads are used: removal renumbers the grains
}

template<int Dim>
double SphDemCoupling<Dim>::stableDeltaT() const
{
    // Explicit Euler on du/dt = -rate (u - v) is stable below 2 / rate and accurate below 1 / rate.
    return dragRate_ > 0 ? 1 / dragRate_ : std::numeric_limits<double>::max();
}

template<int Dim>
std::string SphDemCoupling<Dim>::summary() const
{
    std::ostringstream os;
    os << "SPH-DEM coupling (" << (settings_.twoWay ? "two-way" : "one-way: the water does not feel the grains") << "): drag " << drag_->name() << ", coupling length " << porosity_.couplingLength() << " m ("
       << settings_.couplingLengthRatio << " d), porosity floor " << settings_.minPorosity << ", grain pressure force "
       << (settings_.pressureGradientForce ? "-V_s grad p" : settings_.archimedesBuoyancy ? "Archimedes rho V_s g" : "none");
    return os.str();
}

template<int Dim>
std::string SphDemCoupling<Dim>::stepReport() const
{
    std::ostringstream os;
    os << "Coupling: porosity min " << minPorosity_;
    if (settings_.twoWay) os << ", " << atFloor_.count << " water particles at the floor (" << 100 * atFloor_.massFraction << "% of the water)";
    os << ", " << nWetted_ << " of " << nGrains_
       << " grains wetted, water drag rate " << dragRate_ << " 1/s";
    return os.str();
}

template class SphDemCoupling<2>;
template class SphDemCoupling<3>;

}  // namespace sphdem
