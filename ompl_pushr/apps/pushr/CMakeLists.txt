find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
add_executable(pushr
    main.cpp
    CliSupport.cpp
    CommandLine.cpp
    ValidateCommand.cpp
    GenerateCommand.cpp
    ClcbsCommand.cpp
    AssignCommand.cpp
    PipelineSupport.cpp
    PlanCommand.cpp
    CheckCommand.cpp
    SimulateCommand.cpp
    RunCommand.cpp
    AblationCommand.cpp
    AblationReport.cpp)
target_link_libraries(pushr PRIVATE ompl_pushr_io Boost::program_options)
target_link_libraries(pushr PRIVATE ompl_pushr::pipeline)
target_link_libraries(pushr PRIVATE ompl_pushr::assignment)
target_link_libraries(pushr PRIVATE ompl_pushr::scenario)
target_link_libraries(pushr PRIVATE ompl_pushr::ablation)
target_compile_definitions(pushr PRIVATE
    OMPL_PUSHR_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    OMPL_PUSHR_INSTALLED_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/ompl_pushr")
target_compile_options(pushr PRIVATE -Wall -Wextra)
install(TARGETS pushr RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_pushr)

# StrictOptions.h: strictly parsed, range-checked option values for pushr and the benchmark programs.
add_library(ompl_pushr_strict_options INTERFACE)
target_include_directories(ompl_pushr_strict_options INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ompl_pushr_strict_options INTERFACE Boost::program_options ompl_pushr::io)
