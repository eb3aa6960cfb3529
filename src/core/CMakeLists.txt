configure_file(global/version.H.in ${CMAKE_CURRENT_BINARY_DIR}/version.H)

sphdem_library(core
    SOURCES
        error/FatalError.C
        fileOps/fileOps.C
        dictionary/Token.C
        dictionary/Tokenizer.C
        dictionary/ValueReader.C
        dictionary/Entry.C
        dictionary/Dictionary.C
        dictionary/DictionaryParser.C
        runTimeSelection/RunTimeSelection.C
        global/ArgList.C
        time/Time.C
        time/RunProgress.C
        parallel/ThreadTuner.C
        parallel/MpiSingleton.C
        time/TimeSelector.C
        profiling/PhaseTimers.C
    DEPENDS
        Eigen3::Eigen
        OpenMP::OpenMP_CXX
        MPI::MPI_C
)
target_include_directories(core PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
# MPI's C interface only (its C++ bindings are deprecated and not linked).
target_compile_definitions(core PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
