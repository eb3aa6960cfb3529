// createParticles: makes the initial particle sets of a case from system/createParticlesDict
// (fluid lattices, wall layers, grain packs from boxes, spheres, cylinders, half-spaces and STL
// surfaces) and writes them into the start time directory and VTK/. Everything is built and
// checked before anything is written, so bad input leaves the case untouched.

#include "case/CaseSettings.H"
#include "dictionary/Dictionary.H"
#include "error/FatalError.H"
#include "generation/ParticleGenerator.H"
#include "global/ArgList.H"
#include "io/ParticleOutput.H"
#include "profiling/PhaseTimers.H"
#include "time/Time.H"

#include <chrono>
#include <iomanip>
#include <iostream>

using namespace sphdem;
namespace fs = std::filesystem;

namespace
{

template<int Dim>
void run(const ArgList& args, const Dictionary& dict, PhaseTimers& timers)
{
    const fs::path caseDir = args.caseDir();
    const Time time(caseDir);
    const double startTime = time.controlDict().getOrDefault<double>("startTime", 0.0);
    const KernelSettings kernel = readKernelSettings(caseDir);
    ParticleGenerator<Dim> generator(dict, caseDir, readGravity<Dim>(caseDir), kernel.supportRatio());
    {
        PhaseTimers::Scope s(timers, timers.phase("generation"));
        generator.generate();
    }
    std::cout << "Spacing " << generator.spacing() << " m, kernel support " << kernel.supportRatio() << " spacings\n\n";
    std::cout << std::left << std::setw(16) << "region" << std::setw(12) << "set" << std::setw(8) << "kind" << std::right
              << std::setw(10) << "created" << std::setw(10) << "carved" << "  details\n";
    for (const auto& s : generator.summary())
        std::cout << std::left << std::setw(16) << s.region << std::setw(12) << s.set << std::setw(8) << s.kind << std::right
                  << std::setw(10) << s.created << std::setw(10) << s.carved << "  " << s.detail << '\n';
    std::vector<const ParticleSet<Dim>*> sets;
    std::cout << '\n';
    for (const auto& set : generator.sets())
    {
        if (set.size() == 0)
            throw FatalError("set '" + set.name() + "' is empty after carving: check the order of the regions");
        std::cout << "Set " << set.name() << ": " << set.size() << " " << kindName(set.kind()) << " particles\n";
        sets.push_back(&set);
    }
    PhaseTimers::Scope s(timers, timers.phase("output"));
    const StreamFormat format = streamFormat(time.writeFormat());
    const fs::path written = ParticleOutput<Dim>(caseDir, startTime).write(time.timeName(startTime), startTime, 0, format, sets);
    std::cout << "\nWrote " << written.string() << " and VTK/*.pvd\n";
}

}  // namespace

int main(int argc, char** argv)
{
    try
    {
        ArgList args("createParticles", "Create the initial particle sets of a case from system/createParticlesDict.");
        args.addDictOption("system/createParticlesDict");
        args.addNote("The sets are written into the start time directory (controlDict startTime) and as\n"
                     "VTK/<set>.pvd for ParaView. See doc/createParticles.md for every entry.");
        if (!args.parse(argc, argv)) return 0;
        args.printBanner(std::cout);
        const auto start = std::chrono::steady_clock::now();
        PhaseTimers timers;
        const Dictionary dict = Dictionary::read(args.dictPath());
        const label dimension = dict.getChecked<label>("dimension", [](label d) { return d == 2 || d == 3; }, "2 or 3");
        if (dimension == 2) run<2>(args, dict, timers);
        else run<3>(args, dict, timers);
        timers.report(std::cout, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        std::cout << "\nEnd\n";
        return 0;
    }
    catch (const std::exception& e)
    {
        return reportFatalError(e);
    }
}
