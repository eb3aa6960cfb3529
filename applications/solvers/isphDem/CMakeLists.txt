sphdem_application(isphDem SOURCES isphDem.C CoupledSolver.C CoupledSolverDryRun.C DEPENDS isph dem porosityModels coupling functionObjects decomposition)
