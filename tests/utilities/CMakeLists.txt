# The sphdemDictionary utility end to end; OpenFOAM's foamDictionary reads what it wrote.
add_test(NAME sphdemDictionaryEditing
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/testSphdemDictionary.sh $<TARGET_FILE:sphdemDictionary>)
set_tests_properties(sphdemDictionaryEditing PROPERTIES LABELS utilities)

# sphdemToVTK end to end on a small tank that isphDem ran, and the ParaView state it wrote.
add_test(NAME sphdemToVTKConversion
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/testSphdemToVTK.sh $<TARGET_FILE:createParticles> $<TARGET_FILE:isphDem>
                 $<TARGET_FILE:sphdemToVTK> ${DEBIAN_PYTHON})
set_tests_properties(sphdemToVTKConversion PROPERTIES LABELS utilities)

# scourProfile on a bed of known rows with a hole and flying grains.
add_test(NAME scourProfileKnownBed
         COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_scourProfile.py ${PROJECT_SOURCE_DIR}/utilities/postProcessing/scourProfile/scourProfile)
set_tests_properties(scourProfileKnownBed PROPERTIES LABELS utilities)

# Every program: -help, -version, an unknown option refused (the Python ones as configured for install).
add_test(NAME everyProgramHelpAndVersion
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/testEveryProgram.sh
                 $<TARGET_FILE:createParticles> $<TARGET_FILE:setPorosity> $<TARGET_FILE:isphDem> $<TARGET_FILE:sphdemDictionary>
                 $<TARGET_FILE:sphdemListTimes> $<TARGET_FILE:sphdemToVTK> $<TARGET_FILE:sphdemPostProcess>
                 $<TARGET_FILE:decomposePar> $<TARGET_FILE:reconstructPar>
                 ${PROJECT_BINARY_DIR}/utilities/postProcessing/scourProfile/scourProfile
                 ${PROJECT_BINARY_DIR}/utilities/miscellaneous/checkCase/checkCase)
set_tests_properties(everyProgramHelpAndVersion PROPERTIES LABELS utilities)

# sphdemListTimes on a case of known times: order, selection, -withZero, -rm, errors.
add_test(NAME sphdemListTimesSelection
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/testSphdemListTimes.sh $<TARGET_FILE:sphdemListTimes>)
set_tests_properties(sphdemListTimesSelection PROPERTIES LABELS utilities)

# sphdemPostProcess reproduces a short gate collapse's function-object files from its written times.
add_test(NAME sphdemPostProcessReproducesTheRun
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/testSphdemPostProcess.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(sphdemPostProcessReproducesTheRun PROPERTIES LABELS utilities)

# checkCase on every tutorial: createParticles' counts, a stable step, the case untouched; overlaps refused.
add_test(NAME checkCaseOnEveryTutorial COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/testCheckCase.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(checkCaseOnEveryTutorial PROPERTIES LABELS utilities)

# decomposePar and reconstructPar on a short granular collapse: the merged time is the written
# one, a run continued from it follows the original's to round-off; bad input refused.
add_test(NAME decomposeParReconstructPar
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/testDecomposePar.sh ${DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/tutorials/granularCollapse
                 $<TARGET_FILE:createParticles> $<TARGET_FILE:isphDem> $<TARGET_FILE:decomposePar>
                 $<TARGET_FILE:reconstructPar> $<TARGET_FILE:sphdemDictionary>)
set_tests_properties(decomposeParReconstructPar PROPERTIES LABELS utilities)

# isphDem -parallel on 2 and 4 processes (mpirun, oversubscribed on 2 cores) against the serial
# run; killed with SIGKILL and restarted; wrong process counts and undecomposed cases refused.
add_test(NAME isphDemParallelMatchesSerial
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/testParallelRun.sh ${DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/tutorials/granularCollapse
                 $<TARGET_FILE:createParticles> $<TARGET_FILE:isphDem> $<TARGET_FILE:decomposePar>
                 $<TARGET_FILE:reconstructPar> $<TARGET_FILE:sphdemDictionary>)
set_tests_properties(isphDemParallelMatchesSerial PROPERTIES LABELS utilities TIMEOUT 600)  # (a deadlock fails, not hangs)
