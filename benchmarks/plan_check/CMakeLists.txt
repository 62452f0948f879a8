# plan_check: re-check time and memory of CL-CBS solutions (10, 100, 1000 cars on a seeded empty map), and the
# instance generator it uses.
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
add_executable(clcbs_empty_instance generate_clcbs_instance.cpp EmptyInstance.cpp)
target_link_libraries(clcbs_empty_instance PRIVATE Boost::program_options)
target_compile_options(clcbs_empty_instance PRIVATE -Wall -Wextra)
add_executable(plan_check plan_check.cpp EmptyInstance.cpp)
target_link_libraries(plan_check PRIVATE ompl_pushr::io ompl_pushr::multirobot ompl_pushr::plan ompl::ompl
                                         Boost::program_options)
target_compile_definitions(plan_check PRIVATE OMPL_PUSHR_PUSHR_EXECUTABLE="$<TARGET_FILE:pushr>")
target_compile_options(plan_check PRIVATE -Wall -Wextra)
add_dependencies(plan_check pushr)
