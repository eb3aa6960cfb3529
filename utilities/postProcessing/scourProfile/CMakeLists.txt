# A Python program (Debian's python3 with numpy, matplotlib and vtk): installed with the helper
# module it reads the series with.
install(PROGRAMS scourProfile DESTINATION bin)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/../sphdemPost.py DESTINATION lib/python)
