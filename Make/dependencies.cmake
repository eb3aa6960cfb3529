# Dependency discovery, all from Debian packages (see Make/debianPackages).
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(VTK 9 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonTransforms IOXML IOGeometry FiltersCore FiltersGeneral FiltersModeling FiltersSources)
find_package(GTest REQUIRED)

# SuiteSparse (CHOLMOD) and hypre ship no CMake configs on Debian: locate headers and libraries.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre REQUIRED)
find_library(HYPRE_LIBRARY HYPRE REQUIRED)
# Debian's hypre is built with MPI; sphdem runs it on MPI_COMM_SELF (one process, no mpirun).
find_package(MPI REQUIRED COMPONENTS C)
# Zoltan (Trilinos) cuts a case into subdomains (decomposePar). Its CMake config names the
# development links of Scotch, which Debian's Zoltan package does not install: the library itself
# is enough.
find_path(ZOLTAN_INCLUDE_DIR zoltan.h PATH_SUFFIXES trilinos REQUIRED)
find_library(ZOLTAN_LIBRARY trilinos_zoltan REQUIRED)

find_program(DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT DEBIAN_PYTHON)
    message(FATAL_ERROR "Debian's /usr/bin/python3 (with python3-vtk9) is needed by the tests")
endif()
