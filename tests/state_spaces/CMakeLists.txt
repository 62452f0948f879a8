ompl_pushr_add_test(test_state_spaces
    SOURCES
        CarKinematicsTest.cpp
        DubinsCurveTest.cpp
        PushReedsSheppStateSpaceTest.cpp
        StablePushingTest.cpp
    DEPENDS
        ompl_pushr::state_spaces)

ompl_pushr_add_test(test_state_spaces_planning
    SOURCES
        PushSpacePlanningTest.cpp
    DEPENDS
        ompl_pushr::state_spaces)

# Runs examples/single_robot_push and checks its CSV independently.
if(TARGET single_robot_push)
    ompl_pushr_add_test(test_single_robot_push_example
        SOURCES
            SingleRobotPushExampleTest.cpp)
    add_dependencies(test_single_robot_push_example single_robot_push)
endif()
