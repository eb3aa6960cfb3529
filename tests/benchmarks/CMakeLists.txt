# Benchmarks print figures; they are programs, not tests (see tests/benchmarks/Allrun).
add_executable(benchmarkNeighbourSearch benchmarkNeighbourSearch.C)
target_link_libraries(benchmarkNeighbourSearch PRIVATE particles)
add_executable(benchmarkDem benchmarkDem.C)
target_link_libraries(benchmarkDem PRIVATE dem)
add_executable(benchmarkStream benchmarkStream.C)
target_link_libraries(benchmarkStream PRIVATE OpenMP::OpenMP_CXX)
