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

}  // namespace sphdem
