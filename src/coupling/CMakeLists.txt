sphdem_library(coupling
    SOURCES
        drag/DragModel.C
        porosity/GrainPorosity.C
    DEPENDS
        porosityModels
        dem
)
