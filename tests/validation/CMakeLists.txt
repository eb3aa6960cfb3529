# Validation cases that are not tutorials: each folder with an Allrun runs as a test (its Allrun
# ends with its own check, which fails the run when a bound is broken).
file(GLOB validationRuns RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/Allrun)
foreach(run ${validationRuns})
    get_filename_component(name ${run} DIRECTORY)
    add_test(NAME validation_${name}
             COMMAND bash ${PROJECT_SOURCE_DIR}/tests/runCase.sh ${PROJECT_SOURCE_DIR} tests/validation/${name} ${DEBIAN_PYTHON})
    set_tests_properties(validation_${name} PROPERTIES LABELS validation)
endforeach()
