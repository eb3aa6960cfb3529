sphdem_application(sphdemToVTK SOURCES sphdemToVTK.C DEPENDS particles)
