# Every tutorial runs (a copy of it, in a scratch folder) as OpenFOAM's Alltest does; a tutorial
# may add checks in tests/tutorials/check_<name>.py, run on its results with Debian's python3.
# Tutorials whose Allrun has a -quick flavour (coarser, same physics and outputs) run that here.
set(quickTutorials porousDamBreak gateCollapse gateCollapse3D breakwaterScour)
file(GLOB tutorialRuns RELATIVE ${PROJECT_SOURCE_DIR}/tutorials ${PROJECT_SOURCE_DIR}/tutorials/*/Allrun)
foreach(run ${tutorialRuns})
    get_filename_component(name ${run} DIRECTORY)
    set(options "")
    if(name IN_LIST quickTutorials)
        set(options -quick)
    endif()
    add_test(NAME tutorial_${name}
             COMMAND bash ${PROJECT_SOURCE_DIR}/tests/runCase.sh ${PROJECT_SOURCE_DIR} tutorials/${name} ${DEBIAN_PYTHON} ${options})
    set_tests_properties(tutorial_${name} PROPERTIES LABELS tutorials)
endforeach()

# A tutorial copied out of the tree: refused without etc/bashrc, stopped by a failing step with it.
add_test(NAME tutorial_copiedOutOfTheTree COMMAND bash ${PROJECT_SOURCE_DIR}/tests/tutorials/testCopiedTutorial.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(tutorial_copiedOutOfTheTree PROPERTIES LABELS tutorials)
