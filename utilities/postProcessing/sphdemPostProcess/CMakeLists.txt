sphdem_application(sphdemPostProcess SOURCES sphdemPostProcess.C DEPENDS isph dem coupling functionObjects)
