sphdem_test(testPressureSolvers SOURCES testPressureSolvers.C DEPENDS isph LABELS isph)
sphdem_test(testGamgReuse SOURCES testGamgReuse.C DEPENDS isph LABELS isph)
sphdem_test(testOutlets SOURCES testOutlets.C DEPENDS isph LABELS isph)
sphdem_test(testInlets SOURCES testInlets.C DEPENDS isph LABELS isph)
sphdem_test(testImposedWater SOURCES testImposedWater.C DEPENDS isph LABELS isph)
sphdem_test(testIsphRestart SOURCES testIsphRestart.C DEPENDS isph LABELS isph)
sphdem_test(testEnergyGuard SOURCES testEnergyGuard.C DEPENDS isph LABELS isph)
sphdem_test(testSortByCell SOURCES testSortByCell.C DEPENDS isph LABELS isph)
sphdem_test(testIsphStages SOURCES testIsphStages.C DEPENDS isph LABELS isph)
# The log's progress line on a real run: its ETA after 10% of the run within 30% (installed programs).
# It predicts wall time, so it runs alone (RUN_SERIAL). Its ETA read 0.68-0.69 of the time taken
# in CI; run alone it read 0.58-0.63, since the tank's first steps were cheaper than the later
# ones: the script now checks a run continued from settled water (progressEta.py says why).
add_test(NAME isphDemProgressEta COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/progressEta.py ${PROJECT_SOURCE_DIR})
set_tests_properties(isphDemProgressEta PROPERTIES LABELS isph RUN_SERIAL TRUE)
