#pragma once
// A value reduced over every process of the run (MPI_COMM_WORLD): the one-line collective that
// the parallel pieces share.

#include <mpi.h>

namespace sphdem
{

template<class T>
T allReduce(T v, MPI_Datatype type, MPI_Op op)
{
    T out = v;
    MPI_Allreduce(&v, &out, 1, type, op, MPI_COMM_WORLD);
    return out;
}

}  // namespace sphdem
