sphdem_library(isph
    SOURCES
        pressureSolvers/PressureSolver.C
        pressureSolvers/AutoSolver.C
        pressureSolvers/CholmodSolver.C
        pressureSolvers/EigenIterativeSolvers.C
        pressureSolvers/HypreAmgSolver.C
        pressureSolvers/PcgSolver.C
        pressureSolvers/AggregationAmg.C
        projection/IsphSettings.C
        projection/IsphSolver.C
        projection/Predictor.C
        projection/FreeSurface.C
        projection/PressureEquation.C
        projection/Corrector.C
        projection/Shifting.C
        walls/WallBoundary.C
        openBoundaries/Inlets.C
        openBoundaries/Outlets.C
    DEPENDS
        particles
        ${CHOLMOD_LIBRARY}
        ${HYPRE_LIBRARY}
        MPI::MPI_C
)
target_include_directories(isph PUBLIC ${CHOLMOD_INCLUDE_DIR} PRIVATE ${HYPRE_INCLUDE_DIR})
# MPI's C interface only (its C++ bindings are deprecated and not linked).
target_compile_definitions(isph PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
