sphdem_test(testDragModels SOURCES testDragModels.C DEPENDS coupling LABELS coupling)
