# The pushing simulator and the trial runner: cars under TrackingMPC, blocks under quasistatic contact.
ompl_pushr_add_library(sim
    INCLUDE_DIR ${OMPL_PUSHR_CORE_INCLUDE_DIR}
    SOURCES
        BlockContact.cpp
        Simulator.cpp
        TrialRunner.cpp
    DEPENDS
        ompl_pushr::control ompl_pushr::validity ompl_pushr::state_spaces)
