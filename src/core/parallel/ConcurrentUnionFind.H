#pragma once
// Disjoint sets over 0..n-1 that threads may unite concurrently (lock-free: compare-and-swap on
// the parent links, path halving in find). A root is only ever hooked under a smaller root, so
// once the uniting is over every set's root is its smallest member, whatever the threads'
// interleaving: results built on the roots do not depend on the number of threads.
// (GCC/Clang __atomic builtins on plain integers: C++17 has no std::atomic_ref.)

#include <cstddef>
#include <utility>
#include <vector>

namespace sphdem
{

class ConcurrentUnionFind
{
public:
    // n singletons (storage kept across calls).
    void reset(std::size_t n)
    {
        parent_.resize(n);
        for (std::size_t i = 0; i < n; ++i) parent_[i] = unsigned(i);
    }

    unsigned find(unsigned x)
    {
        while (true)
        {
            unsigned p = __atomic_load_n(&parent_[x], __ATOMIC_ACQUIRE);
            if (p == x) return x;
            const unsigned grand = __atomic_load_n(&parent_[p], __ATOMIC_ACQUIRE);
            // Path halving: x skips to its grandparent (still an ancestor if the swap fails).
            if (grand != p) __atomic_compare_exchange_n(&parent_[x], &p, grand, false, __ATOMIC_ACQ_REL, __ATOMIC_ACQUIRE);
            x = grand;
        }
    }

    void unite(unsigned a, unsigned b)
    {
        while (true)
        {
            a = find(a);
            b = find(b);
            if (a == b) return;
            if (a < b) std::swap(a, b);
            unsigned expected = a;  // a is still a root: hook it under the smaller root b
            if (__atomic_compare_exchange_n(&parent_[a], &expected, b, false, __ATOMIC_ACQ_REL, __ATOMIC_ACQUIRE)) return;
        }
    }

private:
    std::vector<unsigned> parent_;
};

}  // namespace sphdem
