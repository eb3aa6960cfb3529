sphdem_application(isphDem SOURCES isphDem.C DEPENDS isph dem porosityModels coupling functionObjects)
