add_executable(validity_throughput main.cpp)
target_link_libraries(validity_throughput PRIVATE ompl_pushr::validity ompl_pushr::state_spaces)
