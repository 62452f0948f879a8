find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
add_executable(pushr
    main.cpp
    CliSupport.cpp
    ValidateCommand.cpp
    ClcbsCommand.cpp
    AssignCommand.cpp
    PipelineSupport.cpp
    PlanCommand.cpp
    CheckCommand.cpp
    SimulateCommand.cpp
    RunCommand.cpp)
target_link_libraries(pushr PRIVATE ompl_pushr_io Boost::program_options)
target_link_libraries(pushr PRIVATE ompl_pushr::pipeline)
target_link_libraries(pushr PRIVATE ompl_pushr::assignment)
target_compile_definitions(pushr PRIVATE
    OMPL_PUSHR_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    OMPL_PUSHR_INSTALLED_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/ompl_pushr")
target_compile_options(pushr PRIVATE -Wall -Wextra)
install(TARGETS pushr RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_pushr)
