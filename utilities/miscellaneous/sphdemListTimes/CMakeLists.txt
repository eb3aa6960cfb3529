sphdem_application(sphdemListTimes SOURCES sphdemListTimes.C DEPENDS core)
