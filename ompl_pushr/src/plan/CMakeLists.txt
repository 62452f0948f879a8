ompl_pushr_add_library(plan
    INCLUDE_DIR ${OMPL_PUSHR_CORE_INCLUDE_DIR}
    SOURCES
        Trajectory.cpp
        MultiRobotProblem.cpp
        PlanValidator.cpp
        Plan.cpp
        TimeLimit.cpp
    DEPENDS
        ompl_pushr::validity
        fcl)
