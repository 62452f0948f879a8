# The bridge: its ROS-free core always; its ROS nodes (messages, safety on simulated time, the whole loop)
# when ROS 1 was found at configure time, each ROS test with a rosmaster of its own.
ompl_pushr_add_test(test_hw_bridge_core
    SOURCES BridgeCoreTest.cpp BridgeConfigTest.cpp FakeFleetTest.cpp
    DEPENDS ompl_pushr::hw_bridge ompl_pushr::pipeline ompl_pushr::io)

if(NOT OMPL_PUSHR_HAVE_ROS)
    add_test(NAME hw_bridge_ros_tests
        COMMAND sh -c "echo 'hw_bridge: ROS 1 (roscpp, geometry_msgs, std_msgs, rosgraph_msgs, gencpp) was not found when CMake ran: the ROS tests of the bridge are skipped (scripts/setup.sh installs ROS from Debian)'; exit 77")
    set_tests_properties(hw_bridge_ros_tests PROPERTIES SKIP_RETURN_CODE 77)
    return()
endif()

ompl_pushr_add_test(test_hw_bridge_messages
    SOURCES AckermannMessagesTest.cpp
    DEPENDS ompl_pushr::ros)
foreach(_suite RosSafety RosEndToEnd)
    string(REGEX REPLACE "([a-z])([A-Z])" "\\1_\\2" _name ${_suite})
    string(TOLOWER ${_name} _name)
    ompl_pushr_add_test(test_hw_bridge_${_name}
        SOURCES ${_suite}Test.cpp RosTestSupport.cpp
        DEPENDS ompl_pushr_ros_testing ompl_pushr_ros_glue ompl_pushr::pipeline ompl_pushr::io
        TIMEOUT 300)
    target_include_directories(test_hw_bridge_${_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    add_dependencies(test_hw_bridge_${_name} pushr_bridge pushr_fake_car)
endforeach()

# The launch file resolves both nodes in the build tree's ROS package, with and without a plan.
find_program(OMPL_PUSHR_ROSLAUNCH roslaunch)
if(OMPL_PUSHR_ROSLAUNCH)
    set(_launch_env ${CMAKE_COMMAND} -E env ROS_PACKAGE_PATH=${PROJECT_BINARY_DIR}/share
        ROS_HOME=${PROJECT_BINARY_DIR}/test_scratch/roslaunch ROS_MASTER_URI=http://127.0.0.1:1/)
    add_test(NAME hw_bridge.launch_with_plan
        COMMAND ${_launch_env} ${OMPL_PUSHR_ROSLAUNCH} --args /pushr_bridge ompl_pushr_hw_bridge pushr.launch
            config:=c.yaml scenario:=s.yaml plan:=p.json)
    set_tests_properties(hw_bridge.launch_with_plan PROPERTIES
        PASS_REGULAR_EXPRESSION "ompl_pushr_hw_bridge/pushr_bridge --config c.yaml --scenario s.yaml --plan p.json")
    add_test(NAME hw_bridge.launch_fake_cars
        COMMAND ${_launch_env} ${OMPL_PUSHR_ROSLAUNCH} --args /pushr_fake_car ompl_pushr_hw_bridge pushr.launch
            config:=c.yaml scenario:=s.yaml fake:=true)
    set_tests_properties(hw_bridge.launch_fake_cars PROPERTIES
        PASS_REGULAR_EXPRESSION "ompl_pushr_hw_bridge/pushr_fake_car --config c.yaml --scenario s.yaml")
endif()
