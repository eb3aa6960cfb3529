sphdem_application(isphDem SOURCES isphDem.C CoupledSolver.C DEPENDS isph dem porosityModels coupling functionObjects)
