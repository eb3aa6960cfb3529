sphdem_test(testNeighbourSearch SOURCES testNeighbourSearch.C DEPENDS particles LABELS particles)
sphdem_test(testKernels SOURCES testKernels.C DEPENDS particles LABELS particles)
sphdem_test(testParticleIO SOURCES testParticleIO.C DEPENDS particles LABELS particles)
target_compile_definitions(testParticleIO PRIVATE SPHDEM_READ_VTP_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/readVtp.py")
