# Domain decomposition (decomposePar, reconstructPar): Zoltan's geometric partitioners cut every
# particle set of a case by the same subdomains; a run across processes (isphDem -parallel) moves
# its grains and ghosts between them.
sphdem_library(decomposition
    SOURCES
        methods/DecompositionMethod.C
        methods/RcbMethod.C
        methods/RibMethod.C
        methods/HsfcMethod.C
        DecompositionSettings.C
        ZoltanPartition.C
        ZoltanExchange.C
        DistributedGrains.C
        ParallelRun.C
        InteractionRange.C
        GhostLayer.C
        CaseDecomposition.C
    DEPENDS
        coupling
        ${ZOLTAN_LIBRARY}
        MPI::MPI_C
)
target_include_directories(decomposition PRIVATE ${ZOLTAN_INCLUDE_DIR})
target_compile_definitions(decomposition PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
