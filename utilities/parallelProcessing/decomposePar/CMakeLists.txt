sphdem_application(decomposePar SOURCES decomposePar.C DEPENDS decomposition)
