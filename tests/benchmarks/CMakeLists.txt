# Benchmarks print figures; they are programs, not tests (see tests/benchmarks/Allrun).
add_executable(benchmarkNeighbourSearch benchmarkNeighbourSearch.C)
target_link_libraries(benchmarkNeighbourSearch PRIVATE particles)
