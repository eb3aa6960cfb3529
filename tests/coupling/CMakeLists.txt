sphdem_test(testDragModels SOURCES testDragModels.C DEPENDS coupling LABELS coupling)
sphdem_test(testGrainPorosity SOURCES testGrainPorosity.C DEPENDS coupling LABELS coupling)
sphdem_test(testGrainFluidExchange SOURCES testGrainFluidExchange.C DEPENDS coupling LABELS coupling)
sphdem_test(testCouplingSettings SOURCES testCouplingSettings.C DEPENDS coupling LABELS coupling)
