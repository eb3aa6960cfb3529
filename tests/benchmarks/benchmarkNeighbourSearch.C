// Neighbour-list build on jittered lattices (as SPH particles are): cell-list binning, the
// cell-order sort and the CSR pair list, for a given particle count and dimension.
// Prints one line per case; run under OMP_NUM_THREADS=1 and 2 by tests/benchmarks/Allrun.

#include "neighbours/PairList.H"
#include "particleSet/ParticleSet.H"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <random>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace sphdem;

template<int Dim>
void run(long n)
{
    const long side = std::lround(std::pow(double(n), 1.0 / Dim));
    const double dx = 1.0 / double(side);
    const double radius = 2.6 * dx;  // Wendland/cubic support at h = 1.3 dx
    ParticleSet<Dim> set("bench", ParticleKind::fluid);
    const long count = long(std::pow(double(side), Dim));
    set.append(std::size_t(count));
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> jitter(-0.1 * dx, 0.1 * dx);
    std::vector<std::size_t> shuffled(static_cast<std::size_t>(count));
    for (long i = 0; i < count; ++i) shuffled[std::size_t(i)] = std::size_t(i);
    std::shuffle(shuffled.begin(), shuffled.end(), rng);  // start from a memory order unlike space
    for (long i = 0; i < count; ++i)
    {
        long rest = long(shuffled[std::size_t(i)]);
        for (int k = 0; k < Dim; ++k)
        {
            set.position()[std::size_t(i)][k] = (double(rest % side) + 0.5) * dx + jitter(rng);
            rest /= side;
        }
    }
    Domain<Dim> domain;
    domain.lower.setZero();
    domain.upper.setOnes();
    using clock = std::chrono::steady_clock;
    const auto seconds = [](clock::time_point a, clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };

    CellList<Dim> cells;
    PairList pairs;
    // Unsorted first, then sorted by cell (what a solver does every few steps).
    auto t0 = clock::now();
    cells.build(set.position(), radius, domain);
    auto t1 = clock::now();
    buildPairList(set.position(), set.position(), cells, radius, true, pairs);
    auto t2 = clock::now();
    set.reorder(cells.cellOrder());
    auto t3 = clock::now();
    const int repeats = n > 500000 ? 2 : 5;
    double bin = 0, build = 0;
    for (int r = 0; r < repeats; ++r)
    {
        auto a = clock::now();
        cells.build(set.position(), radius, domain);
        auto b = clock::now();
        buildPairList(set.position(), set.position(), cells, radius, true, pairs);
        auto c = clock::now();
        bin += seconds(a, b);
        build += seconds(b, c);
    }
    bin /= repeats;
    build /= repeats;
    int threads = 1;
#ifdef _OPENMP
    threads = omp_get_max_threads();
#endif
    std::printf("%dD %9ld particles %2d thread(s): %5.1f neighbours/particle | unsorted pairs %.3f s | "
                "sort %.3f s | sorted: binning %.3f s, pairs %.3f s = %.1f M pairs/s, %.2f M particles/s\n",
                Dim, count, threads, double(pairs.nPairs()) / double(count), seconds(t1, t2), seconds(t2, t3), bin,
                build, double(pairs.nPairs()) / build / 1e6, double(count) / (bin + build) / 1e6);
    (void)t0;
}

int main(int argc, char** argv)
{
    const long n = argc > 1 ? std::atol(argv[1]) : 100000;
    const int dim = argc > 2 ? std::atoi(argv[2]) : 3;
    if (dim == 2) run<2>(n);
    else run<3>(n);
}
