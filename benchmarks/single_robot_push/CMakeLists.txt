# OMPL's stock planners on the scenarios' single-robot approach and push problems (ompl::tools::Benchmark logs).
add_executable(single_robot_push_benchmark single_robot_push_benchmark.cpp)
target_link_libraries(single_robot_push_benchmark PRIVATE ompl_pushr_benchmark_support)
target_compile_options(single_robot_push_benchmark PRIVATE -Wall -Wextra)
target_compile_definitions(single_robot_push_benchmark PRIVATE
    OMPL_PUSHR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/data/scenarios")
