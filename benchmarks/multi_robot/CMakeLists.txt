# Multi-robot planners (CLCBS, Prioritized, stock OMPL planners) on joint-space problems (ompl::tools::Benchmark logs).
add_executable(multi_robot_benchmark multi_robot_benchmark.cpp)
target_link_libraries(multi_robot_benchmark PRIVATE ompl_pushr_benchmark_support)
target_compile_options(multi_robot_benchmark PRIVATE -Wall -Wextra)
target_compile_definitions(multi_robot_benchmark PRIVATE
    OMPL_PUSHR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/data/scenarios"
    OMPL_PUSHR_CLCBS_DIR="${PROJECT_SOURCE_DIR}/benchmarks/data/clcbs")
