#include "MpiSingleton.H"
#include "error/FatalError.H"

#include <mpi.h>

#include <cstdlib>

namespace sphdem
{

void ensureMpiInitialised(const std::string& user)
{
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (initialised) return;
    if (MPI_Init(nullptr, nullptr) != MPI_SUCCESS) throw FatalError(user + ": MPI could not be initialised");
    std::atexit([] {
        int finalised = 0;
        MPI_Finalized(&finalised);
        if (!finalised) MPI_Finalize();
    });
}

}  // namespace sphdem
