sphdem_application(sphdemDictionary SOURCES sphdemDictionary.C DEPENDS core)
