sphdem_library(isph
    SOURCES
        pressureSolvers/PressureSolver.C
        projection/IsphSettings.C
        projection/IsphSolver.C
    DEPENDS
        particles
        ${CHOLMOD_LIBRARY}
)
target_include_directories(isph PUBLIC ${CHOLMOD_INCLUDE_DIR})
