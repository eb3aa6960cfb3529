sphdem_test(testPressureSolvers SOURCES testPressureSolvers.C DEPENDS isph LABELS isph)
