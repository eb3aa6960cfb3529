# Project-wide compiler options: C++17, warnings as the code's contract, Release by default.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# -O3 without -ffast-math: the NaN/Inf guards and the bit-exact restart tests rely on IEEE semantics.
# -fno-math-errno changes no result (nothing reads errno): a root is then one instruction, not a
# test and a call for negative arguments, and loops with roots may vectorise.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG -march=x86-64-v2 -fno-math-errno")
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Libraries and programs find each other inside platforms/ after installation.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")
set(CMAKE_BUILD_WITH_INSTALL_RPATH OFF)

# -DSPHDEM_SANITIZE=ON (tests/Allsanitize): AddressSanitizer (with its leak checker) and
# UndefinedBehaviorSanitizer in every target; the first report stops the program, so a test fails.
# Build type Sanitize: -O1 keeps the checks fast enough for the unit tests, asserts stay on.
option(SPHDEM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(SPHDEM_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()
set(CMAKE_CXX_FLAGS_SANITIZE "-O1 -g")

# -DSPHDEM_FUZZ=ON with clang (tests/fuzz/Allrun): libFuzzer's coverage, ASan and UBSan in every
# target, so that the fuzz targets see into the libraries they call.
option(SPHDEM_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(SPHDEM_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "SPHDEM_FUZZ needs clang (libFuzzer): cmake -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()
