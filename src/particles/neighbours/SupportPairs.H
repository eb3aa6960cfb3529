#pragma once
// The pairs of a PairList that lie inside the kernel support at one set of positions, with what
// every pair sweep needs of them computed once: the kernel W(|r_ij|) and the gradient factor
// dW/dr / |r_ij| (grad_i W = gradFactor r_ij). A step of ISPH evaluates its geometry at the
// predicted positions in six sweeps (density, pressure matrix, floating clusters, nearest walls,
// pressure gradient, shifting), and the square root and kernel polynomials cost more than
// reading them back. The displacement is not kept: the sweeps recompute x_i - x_j from positions
// near in memory, and storing it too made the fill as slow as what it saved (24 more bytes per
// pair written). Measured on 3D still water, 104k particles, 73 pairs in the support, 1 thread:
// corrector 0.19 -> 0.088 s per step, pressure assembly 0.245 -> 0.215 s.
// Structure of arrays; the entries of particle i keep the candidates' order and sit at
// [begin(i), end(i)), a prefix of the candidates' block of i, so the fill needs no second pass.

#include "PairList.H"

#include <cmath>
#include <vector>

namespace sphdem
{

template<int Dim>
struct SupportPairs
{
    std::vector<std::size_t> offsets{0}, ends;
    std::vector<unsigned> neighbours;
    std::vector<double> W, gradFactor;

    std::size_t nParticles() const { return ends.size(); }
    std::size_t begin(std::size_t i) const { return offsets[i]; }
    std::size_t end(std::size_t i) const { return ends[i]; }
};

// What buildSupportPairs hands its caller of each pair it keeps: the kernel, the gradient factor
// and |r_ij|^2, so that a sum over the pairs that needs no more rides on the build's pass.
struct PairGeometry
{
    double W, gradFactor, r2;
};

// The pairs (i, j) of `candidates` with 0 < |x_i - x_j| < radius; onPair(i, j, geometry) is
// called for each, on the thread that owns i (so it may accumulate into slot i without atomics).
template<int Dim, class Kernel, class OnPair>
void buildSupportPairs(const PairList& candidates, const std::vector<Vector<Dim>>& x, const Domain<Dim>& domain,
                       const Kernel& kernel, double radius, SupportPairs<Dim>& out, OnPair&& onPair)
{
    const std::size_t n = candidates.nParticles();
    const double r2max = radius * radius;
    out.offsets = candidates.offsets;
    out.ends.resize(n);
    out.neighbours.resize(candidates.nPairs());
    out.W.resize(candidates.nPairs());
    out.gradFactor.resize(candidates.nPairs());
#pragma omp parallel for schedule(static)
    for (long li = 0; li < long(n); ++li)
    {
        const std::size_t i = std::size_t(li);
        std::size_t k = candidates.begin(i);
        for (std::size_t q = candidates.begin(i); q < candidates.end(i); ++q)
        {
            const unsigned j = candidates.neighbours[q];
            const Vector<Dim> r = domain.displacement(x[i], x[j]);
            const double r2 = r.squaredNorm();
            if (r2 >= r2max || r2 == 0) continue;
            const double rn = std::sqrt(r2);
            out.neighbours[k] = j;
            out.W[k] = kernel.W(rn);
            out.gradFactor[k] = kernel.dWdr(rn) / rn;
            onPair(i, j, PairGeometry{out.W[k], out.gradFactor[k], r2});
            ++k;
        }
        out.ends[i] = k;
    }
}

}  // namespace sphdem
