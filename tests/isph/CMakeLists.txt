sphdem_test(testPressureSolvers SOURCES testPressureSolvers.C DEPENDS isph LABELS isph)
sphdem_test(testOutlets SOURCES testOutlets.C DEPENDS isph LABELS isph)
sphdem_test(testInlets SOURCES testInlets.C DEPENDS isph LABELS isph)
sphdem_test(testImposedWater SOURCES testImposedWater.C DEPENDS isph LABELS isph)
