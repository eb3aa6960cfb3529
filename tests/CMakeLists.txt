# Unit and verification tests (GoogleTest through ctest); see README "Testing".
add_subdirectory(core)
