add_subdirectory(solvers/isphDem)
