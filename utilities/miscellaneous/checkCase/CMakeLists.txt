# A Python program (Debian's python3) that drives createParticles, setPorosity and isphDem -dryRun
# on a scratch copy of a case; the release is written into the installed copy (-version).
configure_file(checkCase ${CMAKE_CURRENT_BINARY_DIR}/checkCase @ONLY)
install(PROGRAMS ${CMAKE_CURRENT_BINARY_DIR}/checkCase DESTINATION bin)
