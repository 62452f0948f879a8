find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(Threads REQUIRED)
add_executable(pushr_stress main.cpp)
target_link_libraries(pushr_stress PRIVATE ompl_pushr::pipeline ompl_pushr::io ompl_pushr::scenario
                                           ompl_pushr_strict_options Threads::Threads)
target_compile_options(pushr_stress PRIVATE -Wall -Wextra)
