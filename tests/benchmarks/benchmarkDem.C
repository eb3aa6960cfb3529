// DEM throughput: a dense bed of grains (square or cubic lattice at spacing d, diameters up to
// 0.1% larger, so every neighbour touches) in a box under gravity, linear contacts with friction. Prints grain-steps
// and contact-steps per second (sub-steps of t_c / 50) for a grain count and dimension; run
// under OMP_NUM_THREADS=1 and 2 by tests/benchmarks/Allrun. An optional third argument spaces
// the lattice at that many d: at 1.05 the same neighbours are listed (within the skin of 0.1 d)
// but none touches, so the two runs' difference is the cost of a contact beyond a listed pair
// (what the work measure of a run across processes weighs).

#include "profiling/PhaseTimers.H"
#include "solver/DemSolver.H"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace sphdem;

template<int Dim>
void run(long n, double spacing)
{
    const double d = 2.7e-3;
    const long side = std::lround(std::pow(double(n), 1.0 / Dim));
    ParticleSet<Dim> grains("grains", ParticleKind::grain);
    auto& U = grains.template addField<Vector<Dim>>("U");
    auto& D = grains.template addField<scalar>("d");
    auto& M = grains.template addField<scalar>("mass");
    const long count = long(std::pow(double(side), Dim));
    grains.append(std::size_t(count));
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> size(d, 1.001 * d);
    for (long i = 0; i < count; ++i)
    {
        long rest = i;
        for (int k = 0; k < Dim; ++k)
        {
            grains.position()[std::size_t(i)][k] = (double(rest % side) + 0.5) * spacing * d;
            rest /= side;
        }
        D[std::size_t(i)] = size(rng);
        M[std::size_t(i)] = 2500 * M_PI / 6 * std::pow(D[std::size_t(i)], 3);
        U[std::size_t(i)].setZero();
    }
    const double L = double(side) * spacing * d;
    std::string box = Dim == 2 ? "min (0 0); max (" + std::to_string(L) + " 1);"
                               : "min (0 0 0); max (" + std::to_string(L) + " " + std::to_string(L) + " 1);";
    const std::string text = "contactModel { normal linear; tangential linear; rolling none; }\n"
                             "grainGrain { collisionTime 1e-4; restitution 0.5; friction 0.5; }\n"
                             "grainWall { collisionTime 1e-4; restitution 0.5; friction 0.5; }\n"
                             "walls { tank { type box; " + box + " side inside; } }\n";
    Vector<Dim> g = Vector<Dim>::Zero();
    g[Dim - 1] = -9.81;
    PhaseTimers timers;
    DemSolver<Dim> dem(grains, DemSettings<Dim>::parse(Dictionary::parse(text, "demProperties")), g,
                       std::filesystem::temp_directory_path(), 0, timers);
    const double h = dem.subStep();
    dem.advance(200 * h);  // let the bed start settling
    const long steps = n >= 100000 ? 200 : 1000;
    double contacts = 0;
    const double c0 = timers.seconds("DEM contacts"), s0 = timers.seconds("DEM neighbour search"),
                 i0 = timers.seconds("DEM integration");
    const auto start = std::chrono::steady_clock::now();
    for (long s = 0; s < steps / 50; ++s)
    {
        dem.advance(50 * h);
        contacts += double(dem.nGrainContacts() + dem.nWallContacts());
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    contacts /= double(steps / 50);
    int threads = 1;
#ifdef _OPENMP
    threads = omp_get_max_threads();
#endif
    std::printf("DEM %dD %8ld grains  %5.2f contacts/grain  %5.2f pairs/grain  %d thread(s): %6.2f M grain-steps/s  %6.2f M contact-steps/s"
                "  (contacts %.0f%%, search %.0f%%, integration %.0f%%)\n",
                Dim, count, contacts / double(count), double(dem.nPairs()) / double(count), threads, double(count) * double(steps) / seconds / 1e6,
                contacts * double(steps) / seconds / 1e6, 100 * (timers.seconds("DEM contacts") - c0) / seconds,
                100 * (timers.seconds("DEM neighbour search") - s0) / seconds,
                100 * (timers.seconds("DEM integration") - i0) / seconds);
}

int main(int argc, char** argv)
{
    if (argc != 3 && argc != 4)
    {
        std::fprintf(stderr, "usage: benchmarkDem <2|3> <grain count> [lattice spacing / d, default 1]\n");
        return 1;
    }
    const long n = std::atol(argv[2]);
    const double spacing = argc == 4 ? std::atof(argv[3]) : 1.0;
    if (std::atoi(argv[1]) == 2) run<2>(n, spacing);
    else run<3>(n, spacing);
    return 0;
}
