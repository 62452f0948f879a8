# Examples: small programs that show how to use ompl_pushr from a plain OMPL pipeline.
add_executable(single_robot_push single_robot_push.cpp)
target_link_libraries(single_robot_push PRIVATE ompl_pushr::io ompl_pushr::validity ompl_pushr::state_spaces)
target_compile_definitions(single_robot_push PRIVATE OMPL_PUSHR_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# The README's "In your own OMPL pipeline" snippet, quoted from this file.
add_executable(own_pipeline own_pipeline.cpp)
target_link_libraries(own_pipeline PRIVATE ompl_pushr::validity ompl_pushr::state_spaces)

if(OMPL_PUSHR_BUILD_TESTS)
    add_test(NAME examples.own_pipeline COMMAND own_pipeline)
    set_tests_properties(examples.own_pipeline PROPERTIES TIMEOUT 60 LABELS examples
        PASS_REGULAR_EXPRESSION "pushed [0-9.]+ m around the box in [0-9]+ states, valid"
        FAIL_REGULAR_EXPRESSION "INVALID")
endif()

# The API documentation's multi-robot tutorial (docs/api/multirobot-tutorial.md quotes it).
add_executable(multi_robot_tutorial multi_robot_tutorial.cpp)
target_link_libraries(multi_robot_tutorial PRIVATE ompl_pushr::multirobot)
if(OMPL_PUSHR_BUILD_TESTS)
    add_test(NAME examples.multi_robot_tutorial COMMAND multi_robot_tutorial)
    set_tests_properties(examples.multi_robot_tutorial PROPERTIES TIMEOUT 60 LABELS examples
        PASS_REGULAR_EXPRESSION "CLCBS: exact solution, [0-9]+ waypoints, makespan [0-9.]+ s, plan checker: valid"
        FAIL_REGULAR_EXPRESSION "INVALID")
endif()
