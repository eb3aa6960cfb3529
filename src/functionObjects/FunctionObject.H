#pragma once
// Function objects: measurements taken while a run goes, declared as OpenFOAM declares them in
// system/controlDict,
//     functions
//     {
//         <name> { type <type>; writeControl timeStep; writeInterval 1; ... }
//     }
// and written to postProcessing/<name>/<startTime>/<name>.dat: a comment header naming the
// columns, then one line per measurement, flushed as written (a killed run keeps every line
// before). A restart writes into a new <startTime> folder, so nothing written before is touched.
// Types (see FunctionObject<Dim>::names; each adds itself to Table in its own file): probes,
// waterLevel, forces, front, grainStatistics, porosityStatistics.
//   writeControl  timeStep           every writeInterval steps (the default, interval 1)
//                 writeTime          with the fields (controlDict's writeControl)
//                 runTime            every writeInterval seconds of simulated time, at the first
//                 adjustableRunTime  step at or after each (the step is not adjusted for it)
//                 onEnd              once, at the last step
// 2D quantities are per unit depth, as the water is.

#include "dictionary/Dictionary.H"
#include "particleSet/ParticleSet.H"
#include "runTimeSelection/RunTimeSelection.H"

#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace sphdem
{

// What a function object sees after a step. Sets the case does not have are null.
template<int Dim>
struct RunState
{
    double time = 0;
    long timeIndex = 0;
    bool writeTime = false;  // the fields are written at this step
    bool lastStep = false;
    const ParticleSet<Dim>* water = nullptr;
    const ParticleSet<Dim>* grains = nullptr;
    std::vector<const ParticleSet<Dim>*> wallSets;  // in the order of the walls the solver joined
    double smoothingLength = 0;                      // the water's h [m]
    double spacing = 0;                              // the water's lattice spacing [m]
    double rho = 1000;                               // the water's reference density [kg/m^3]
    Vector<Dim> gravity = Vector<Dim>::Zero();
    // The coupling's porosity floor (couplingProperties minPorosity) where the grains set the
    // water's porosity; nan otherwise.
    double porosityFloor = std::numeric_limits<double>::quiet_NaN();
    // The water's force on each wall particle (the joined walls) at this step [N; 2D N/m]; the
    // solver evaluates it once per step, however many forces objects ask.
    struct WallForces
    {
        std::vector<Vector<Dim>> pressure, viscous;
    };
    std::function<const WallForces&()> waterOnWalls;
    // The grains' contact force on the DEM wall of that name (constant/demProperties walls) [N; 2D N/m].
    std::function<Vector<Dim>(const std::string& wall)> grainsOnWall;
    // The grains' rotational kinetic energy [J] (the DEM knows their moments of inertia).
    std::function<double()> grainRotationalEnergy;
};

// Where the function objects of a run write.
struct FunctionObjectContext
{
    std::filesystem::path caseDir;
    std::string startTimeName;  // postProcessing/<name>/<startTimeName>/
};

template<int Dim>
class FunctionObject
{
public:
    FunctionObject(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);
    virtual ~FunctionObject() = default;

    static std::unique_ptr<FunctionObject> New(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);
    static std::vector<std::string> names();
    using Table = RunTimeSelectionTable<FunctionObject, const std::string&, const Dictionary&, const FunctionObjectContext&>;

    const std::string& name() const { return name_; }
    const std::filesystem::path& file() const { return file_; }

    // Before the first step: checks what the object refers to (set and wall names) against the
    // run, so that a misspelt name stops the run before it writes anything.
    virtual void start(const RunState<Dim>& state) {}
    // Measures and writes a line when writeControl says this step is due.
    void execute(const RunState<Dim>& state);
    bool due(const RunState<Dim>& state) const;

protected:
    // The lines of the header before the column names ("# " is added), and the column names
    // after Time; asked for once, at the first measurement.
    virtual std::vector<std::string> describe(const RunState<Dim>& state) const { return {}; }
    virtual std::vector<std::string> columns(const RunState<Dim>& state) const = 0;
    // One value per column.
    virtual std::vector<double> measure(const RunState<Dim>& state) = 0;

    const Dictionary& dict() const { return dict_; }
    // "x", "y", "z" for column names.
    static const char* axisName(int d) { return d == 0 ? "x" : d == 1 ? "y" : "z"; }
    // "entry 'functions.<name>.<key>'" for messages (the kept copy of the dictionary has no parent).
    std::string where(const std::string& key) const { return "entry '" + scope_ + "." + key + "'"; }

private:
    enum class WriteControl { timeStep, writeTime, runTime, onEnd };
    long runTimeInterval(const RunState<Dim>& state) const;

    std::string name_;
    Dictionary dict_;
    std::string scope_;
    std::filesystem::path file_;
    WriteControl control_ = WriteControl::timeStep;
    double interval_ = 1;
    long firstIndex_ = -1, lastInterval_ = -1;
    double firstTime_ = 0;
    std::size_t nColumns_ = 0;
    std::ofstream out_;
};

extern template class FunctionObject<2>;
extern template class FunctionObject<3>;
extern template class RunTimeSelectionTable<FunctionObject<2>, const std::string&, const Dictionary&, const FunctionObjectContext&>;
extern template class RunTimeSelectionTable<FunctionObject<3>, const std::string&, const Dictionary&, const FunctionObjectContext&>;

}  // namespace sphdem
