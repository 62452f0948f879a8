# The shared tracking MPC (simulator and hardware): I/O-free, plain values in and out.
ompl_pushr_add_library(control
    INCLUDE_DIR ${OMPL_PUSHR_CORE_INCLUDE_DIR}
    SOURCES
        MPCParameters.cpp
        ControlLibrary.cpp
        ReferencePath.cpp
        TrackingMPC.cpp
    DEPENDS
        ompl_pushr::plan ompl_pushr::validity)
