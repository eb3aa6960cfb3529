# Every tutorial runs (a copy of it, in a scratch folder) as OpenFOAM's Alltest does; a tutorial
# may add checks in tests/tutorials/check_<name>.py, run on its results with Debian's python3.
file(GLOB tutorialRuns RELATIVE ${PROJECT_SOURCE_DIR}/tutorials ${PROJECT_SOURCE_DIR}/tutorials/*/Allrun)
foreach(run ${tutorialRuns})
    get_filename_component(name ${run} DIRECTORY)
    add_test(NAME tutorial_${name}
             COMMAND bash ${PROJECT_SOURCE_DIR}/tests/runCase.sh ${PROJECT_SOURCE_DIR} tutorials/${name} ${DEBIAN_PYTHON})
    set_tests_properties(tutorial_${name} PROPERTIES LABELS tutorials)
endforeach()
