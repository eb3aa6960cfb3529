sphdem_library(coupling
    SOURCES
        drag/DragModel.C
    DEPENDS
        porosityModels
        dem
)
