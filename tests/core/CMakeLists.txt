sphdem_test(testDictionary SOURCES testDictionary.C DEPENDS core LABELS core)
sphdem_test(testTime SOURCES testTime.C DEPENDS core LABELS core)
sphdem_test(testRunProgress SOURCES testRunProgress.C DEPENDS core LABELS core)
sphdem_test(testArgList SOURCES testArgList.C DEPENDS core LABELS core)
sphdem_test(testRunTimeSelection SOURCES testRunTimeSelection.C DEPENDS core LABELS core)
# Our parser against OpenFOAM's own foamDictionary over every dictionary of openfoam-examples.
sphdem_test(testFoamDictionaryAgreement SOURCES testFoamDictionaryAgreement.C DEPENDS core LABELS "core;openfoam")
sphdem_test(testConcurrentUnionFind SOURCES testConcurrentUnionFind.C DEPENDS core LABELS core)
sphdem_test(testThreadTuner SOURCES testThreadTuner.C DEPENDS core LABELS core)
