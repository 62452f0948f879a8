ompl_pushr_add_library(plan
    INCLUDE_DIR ${OMPL_PUSHR_CORE_INCLUDE_DIR}
    SOURCES
        Trajectory.cpp
        MultiRobotProblem.cpp
        PlanViolation.cpp
        PlanValidator.cpp
        PlanChecker.cpp
        Plan.cpp
        TimeLimit.cpp
        detail/ViolationLog.cpp
        detail/MotionModel.cpp
        detail/TrajectoryKinematics.cpp
        detail/BlockTracker.cpp
        detail/ContinuousPairCheck.cpp
        detail/Broadphase.cpp
        detail/ContinuousCheck.cpp
    DEPENDS
        ompl_pushr::validity
        fcl)
target_include_directories(ompl_pushr_plan PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
