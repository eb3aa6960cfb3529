# One-line declarations of libraries, applications and tests, so each folder's
# CMakeLists.txt states only what it builds from what.
include(GNUInstallDirs)

# sphdem_library(<name> SOURCES ... [DEPENDS ...])  ->  libsphdem<Name>.so
function(sphdem_library name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
    add_library(${name} SHARED ${ARG_SOURCES})
    set_target_properties(${name} PROPERTIES OUTPUT_NAME sphdem_${name})
    target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} PUBLIC ${ARG_DEPENDS})
    install(TARGETS ${name} LIBRARY DESTINATION lib)
endfunction()

# sphdem_application(<name> SOURCES ... [DEPENDS ...])  ->  platforms/bin/<name>
function(sphdem_application name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_DEPENDS})
    install(TARGETS ${name} RUNTIME DESTINATION bin)
endfunction()

# sphdem_test(<name> SOURCES ... [DEPENDS ...] [LABELS ...])  ->  a GoogleTest binary registered with ctest
function(sphdem_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;LABELS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest_main)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
    target_compile_definitions(${name} PRIVATE
        SPHDEM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
        SPHDEM_PYTHON="${DEBIAN_PYTHON}")
    gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()
