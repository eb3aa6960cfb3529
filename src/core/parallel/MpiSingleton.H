#pragma once
// MPI for the libraries that need it in a process started without mpirun (hypre's BoomerAMG,
// Zoltan's partitioners run on one process): initialised on first use, finalised at exit.
// Finalisers a library registers with std::atexit after this call run before MPI_Finalize.

#include <string>

namespace sphdem
{

// FatalError naming `user` if MPI cannot be initialised.
void ensureMpiInitialised(const std::string& user);

}  // namespace sphdem
