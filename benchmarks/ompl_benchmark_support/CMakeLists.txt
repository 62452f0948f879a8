# What the ompl::tools::Benchmark programs (single_robot_push, multi_robot) share: their problems and runner.
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
add_library(ompl_pushr_benchmark_support STATIC BenchmarkProblems.cpp OmplBenchmarkRunner.cpp)
target_include_directories(ompl_pushr_benchmark_support PUBLIC
    ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/benchmarks/pushr_planning)  # PaperBenchmarkSupport.h: scenario list, parseCommandLine
target_link_libraries(ompl_pushr_benchmark_support PUBLIC
    ompl_pushr::pipeline ompl_pushr::multirobot ompl_pushr::io ompl_pushr_strict_options)
target_compile_options(ompl_pushr_benchmark_support PRIVATE -Wall -Wextra)
