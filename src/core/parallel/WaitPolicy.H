#pragma once
// Whether idle OpenMP threads sleep between parallel loops (OMP_WAIT_POLICY=PASSIVE, as the test
// suite runs programs side by side) rather than spin (the default). Asleep, every parallel loop
// wakes them with a system call, which on this project's reference machine costs more than a
// loop over a few thousand particles: loops that run many times per step on few items pick
// their thread threshold by it.

#include <cstdlib>
#include <cstring>
#include <strings.h>

namespace sphdem
{

inline bool passiveWaitPolicy()
{
    static const bool passive = [] {
        const char* policy = std::getenv("OMP_WAIT_POLICY");
        return policy && strcasecmp(policy, "passive") == 0;
    }();
    return passive;
}

// Whether a loop over n cheap items (a vector update, a row of a sparse product) pays for the
// threads: from 2000 items while they spin, from 20 000 while they sleep (measured on PcgSolver's
// loops).
inline bool worthThreading(std::size_t n)
{
    return n > (passiveWaitPolicy() ? 20000u : 2000u);
}

}  // namespace sphdem
