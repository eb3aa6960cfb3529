# Libraries depend downwards only: core <- particles <- (isph, dem, functionObjects); isph <- porosityModels (a medium is a
# term of the water's equation); (porosityModels, dem) <- coupling.
add_subdirectory(core)
add_subdirectory(particles)
add_subdirectory(isph)
add_subdirectory(dem)
add_subdirectory(porosityModels)
add_subdirectory(coupling)
add_subdirectory(functionObjects)
add_subdirectory(decomposition)
