# Examples: small programs that show how to use ompl_pushr from a plain OMPL pipeline.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/single_robot_push.cpp)
    add_executable(single_robot_push single_robot_push.cpp)
    target_link_libraries(single_robot_push PRIVATE ompl_pushr::io ompl_pushr::validity ompl_pushr::state_spaces)
endif()
