# Scenarios made in code: the random generator of solvable PuSHR scenarios (pushr generate, pushr_stress).
ompl_pushr_add_library(scenario
    INCLUDE_DIR ${OMPL_PUSHR_CORE_INCLUDE_DIR}
    SOURCES
        ScenarioGenerator.cpp
        detail/CarReachability.cpp
    DEPENDS
        ompl_pushr::validity)
