# The bad-input suite: every broken input of corpus must give one clear error (run.py says what
# that means). It runs the installed programs (Allwmake installs before ctest runs).
add_test(NAME badInput
         COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run.py ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(badInput PROPERTIES LABELS badInput ENVIRONMENT SPHDEM_PROJECT_DIR=${PROJECT_SOURCE_DIR})
