// The memory-bandwidth yardstick of the benchmarks: McCalpin's STREAM triad a = b + s c on
// arrays far larger than the caches, with OpenMP (first-touch placement in the same loop
// schedule). Prints the best of ten passes in GB/s, counting 24 bytes per element (two loads
// and a store; write-allocate traffic not counted, as STREAM does not).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>

#ifdef _OPENMP
#include <omp.h>
#endif

int main(int argc, char** argv)
{
    const long n = argc > 1 ? std::atol(argv[1]) : 40'000'000;  // 3 x 320 MB
    if (n <= 0)
    {
        std::fprintf(stderr, "usage: benchmarkStream [array length > 0]\n");
        return 1;
    }
    std::unique_ptr<double[]> a(new double[std::size_t(n)]), b(new double[std::size_t(n)]), c(new double[std::size_t(n)]);
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        a[i] = 0.0;
        b[i] = 1.0;
        c[i] = 2.0;
    }
    const double s = 3.0;
    double best = 1e30;
    for (int pass = 0; pass < 10; ++pass)
    {
        const auto start = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(static)
        for (long i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    int threads = 1;
#ifdef _OPENMP
    threads = omp_get_max_threads();
#endif
    if (a[n / 2] != 7.0)  // keeps the loop from being optimised away, and checks it
    {
        std::fprintf(stderr, "STREAM triad computed %g, expected 7\n", a[n / 2]);
        return 1;
    }
    std::printf("STREAM triad  %ld doubles  %d thread(s): %6.1f GB/s\n", n, threads, 24.0 * double(n) / best / 1e9);
    return 0;
}
