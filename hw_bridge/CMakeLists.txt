# The hardware bridge: runs PuSHR plans on MuSHR cars over ROS 1 with the simulator's TrackingMPC.
#
# The bridge's logic (configuration, safety state machine, shared schedule, one MPC per car) and the fake
# fleet (the simulator behind the cars' topics) are ROS-free: the library ompl_pushr::hw_bridge always builds
# and is tested without ROS. The two ROS 1 nodes, pushr_bridge and pushr_fake_car, are thin wrappers built
# only when Debian's roscpp, geometry_msgs, std_msgs, rosgraph_msgs and gencpp are found.
ompl_pushr_add_library(hw_bridge
    SOURCES
        src/BridgeConfig.cpp
        src/BridgeCore.cpp
        src/FakeFleet.cpp
    DEPENDS
        ompl_pushr::sim ompl_pushr::control ompl_pushr::io ompl_pushr::pipeline yaml-cpp)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# --- ROS 1 -------------------------------------------------------------------------------------------
option(OMPL_PUSHR_WITH_ROS "Build the ROS 1 nodes of hw_bridge when ROS 1 is found" ON)
set(OMPL_PUSHR_HAVE_ROS OFF CACHE INTERNAL "whether the ROS 1 nodes of hw_bridge are built")
if(NOT OMPL_PUSHR_WITH_ROS)
    return()
endif()

find_package(roscpp CONFIG QUIET)
find_package(std_msgs CONFIG QUIET)
find_package(geometry_msgs CONFIG QUIET)
find_package(rosgraph_msgs CONFIG QUIET)
# gencpp's CMake package needs catkin; its generator and template are enough here.
find_program(OMPL_PUSHR_GENCPP gen_cpp.py PATHS /usr/lib/gencpp NO_DEFAULT_PATH)
find_path(OMPL_PUSHR_GENCPP_TEMPLATES msg.h.template PATHS /usr/share/gencpp NO_DEFAULT_PATH)
# gen_cpp.py runs under Debian's own Python (genmsg lives in its dist-packages, not in a pyenv or venv).
find_program(OMPL_PUSHR_ROS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(_ros_missing "")
foreach(_package roscpp std_msgs geometry_msgs rosgraph_msgs)
    if(NOT ${_package}_FOUND)
        list(APPEND _ros_missing ${_package})
    endif()
endforeach()
if(NOT OMPL_PUSHR_GENCPP OR NOT OMPL_PUSHR_GENCPP_TEMPLATES OR NOT OMPL_PUSHR_ROS_PYTHON)
    list(APPEND _ros_missing "python3-gencpp")
elseif(OMPL_PUSHR_ROS_PYTHON)
    execute_process(COMMAND ${OMPL_PUSHR_ROS_PYTHON} -c "import genmsg, gencpp"
        RESULT_VARIABLE _genmsg_result OUTPUT_QUIET ERROR_QUIET)
    if(NOT _genmsg_result EQUAL 0)
        list(APPEND _ros_missing "python3-genmsg")
    endif()
endif()
# std_msgs/Header.msg, which AckermannDriveStamped's MD5 sum includes.
find_path(OMPL_PUSHR_STD_MSGS_DIR Header.msg PATHS ${std_msgs_DIR}/../msg /usr/share/std_msgs/msg NO_DEFAULT_PATH)
if(NOT OMPL_PUSHR_STD_MSGS_DIR)
    list(APPEND _ros_missing "ros-std-msgs")
endif()
if(_ros_missing)
    message(STATUS "hw_bridge: ROS 1 not found (missing: ${_ros_missing}); "
                   "building the bridge library without the ROS nodes")
    return()
endif()
message(STATUS "hw_bridge: ROS 1 found (roscpp ${roscpp_VERSION}); building pushr_bridge and pushr_fake_car")
set(OMPL_PUSHR_HAVE_ROS ON CACHE INTERNAL "whether the ROS 1 nodes of hw_bridge are built")

# ackermann_msgs: Debian has no package, so its C++ headers are generated here from msg/ (see msg/README.md).
set(_msg_dir ${CMAKE_CURRENT_SOURCE_DIR}/msg)
set(_generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(_ackermann_headers "")
foreach(_message AckermannDrive AckermannDriveStamped)
    set(_header ${_generated}/ackermann_msgs/${_message}.h)
    add_custom_command(OUTPUT ${_header}
        COMMAND ${OMPL_PUSHR_ROS_PYTHON} ${OMPL_PUSHR_GENCPP} ${_msg_dir}/${_message}.msg
            -p ackermann_msgs -Iackermann_msgs:${_msg_dir} -Istd_msgs:${OMPL_PUSHR_STD_MSGS_DIR}
            -o ${_generated}/ackermann_msgs -e ${OMPL_PUSHR_GENCPP_TEMPLATES}
        DEPENDS ${_msg_dir}/AckermannDrive.msg ${_msg_dir}/${_message}.msg ${OMPL_PUSHR_GENCPP}
        COMMENT "gencpp: ackermann_msgs/${_message}")
    list(APPEND _ackermann_headers ${_header})
endforeach()
add_custom_target(ompl_pushr_ackermann_msgs_generate DEPENDS ${_ackermann_headers})
add_library(ompl_pushr_ackermann_msgs INTERFACE)
add_library(ompl_pushr::ackermann_msgs ALIAS ompl_pushr_ackermann_msgs)
add_dependencies(ompl_pushr_ackermann_msgs ompl_pushr_ackermann_msgs_generate)
target_include_directories(ompl_pushr_ackermann_msgs INTERFACE ${_generated})

# Everything a ROS node of ours links: roscpp, the message headers (std_msgs and geometry_msgs are header-only).
add_library(ompl_pushr_ros INTERFACE)
add_library(ompl_pushr::ros ALIAS ompl_pushr_ros)
target_include_directories(ompl_pushr_ros SYSTEM INTERFACE ${roscpp_INCLUDE_DIRS} ${std_msgs_INCLUDE_DIRS}
    ${geometry_msgs_INCLUDE_DIRS} ${rosgraph_msgs_INCLUDE_DIRS})
target_link_libraries(ompl_pushr_ros INTERFACE ${roscpp_LIBRARIES} ompl_pushr::ackermann_msgs)

# The ROS glue the two nodes share (message conversions, command-line options).
add_library(ompl_pushr_ros_glue STATIC nodes/RosGlue.cpp)
target_include_directories(ompl_pushr_ros_glue PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/nodes)
target_link_libraries(ompl_pushr_ros_glue PUBLIC ompl_pushr::hw_bridge ompl_pushr::ros)

foreach(_node pushr_bridge pushr_fake_car)
    add_executable(${_node} nodes/${_node}.cpp)
    target_link_libraries(${_node} PRIVATE ompl_pushr_ros_glue)
    target_compile_options(${_node} PRIVATE -Wall -Wextra)
endforeach()

# Processes for the ROS tests and the latency benchmark: a rosmaster on a free loopback port and child nodes.
add_library(ompl_pushr_ros_testing STATIC testing/RosProcesses.cpp)
target_include_directories(ompl_pushr_ros_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/testing)
target_link_libraries(ompl_pushr_ros_testing PUBLIC ompl_pushr::ros)

if(OMPL_PUSHR_BUILD_BENCHMARKS)
    add_executable(benchmark_bridge_latency benchmarks/BridgeLatencyBenchmark.cpp)
    target_link_libraries(benchmark_bridge_latency PRIVATE ompl_pushr_ros_testing ompl_pushr_ros_glue
        ompl_pushr::pipeline ompl_pushr::io)
    target_compile_definitions(benchmark_bridge_latency PRIVATE
        OMPL_PUSHR_SOURCE_DIR="${PROJECT_SOURCE_DIR}" OMPL_PUSHR_BINARY_DIR="${PROJECT_BINARY_DIR}")
endif()

# A ROS package in the build tree, so that roslaunch finds the nodes and the launch file:
#   ROS_PACKAGE_PATH=build/share roslaunch ompl_pushr_hw_bridge pushr.launch config:=... scenario:=...
set(_package ${PROJECT_BINARY_DIR}/share/ompl_pushr_hw_bridge)
file(MAKE_DIRECTORY ${_package})
configure_file(package.xml.in ${_package}/package.xml @ONLY)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/launch ${_package}/launch SYMBOLIC)
foreach(_node pushr_bridge pushr_fake_car)
    file(CREATE_LINK ${PROJECT_BINARY_DIR}/bin/${_node} ${_package}/${_node} SYMBOLIC)
endforeach()
