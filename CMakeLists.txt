cmake_minimum_required(VERSION 3.18)
project(sphdem VERSION 0.1.0 LANGUAGES C CXX)  # C: for MPI, which hypre needs

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/Make)
include(compilerOptions)
include(dependencies)
include(helpers)
include(GoogleTest)
enable_testing()

add_subdirectory(src)
add_subdirectory(applications)
add_subdirectory(utilities)
add_subdirectory(tests)
