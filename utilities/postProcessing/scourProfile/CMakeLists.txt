# A Python program (Debian's python3 with numpy, matplotlib and vtk): installed with the helper
# module it reads the series with.
# The release is written into the installed copy (-version); the source tree's says "source tree".
configure_file(scourProfile ${CMAKE_CURRENT_BINARY_DIR}/scourProfile @ONLY)
install(PROGRAMS ${CMAKE_CURRENT_BINARY_DIR}/scourProfile DESTINATION bin)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/../sphdemPost.py DESTINATION lib/python)
