# Hostile input and resource limits (issue 12). The catalogue of command lines (HostileCases.cpp) is
# shared with benchmarks/hostile_input, which times the same cases.
ompl_pushr_add_test(hostile_cli_test
    SOURCES HostileCliTest.cpp HostileCases.cpp ChildProcess.cpp
    TIMEOUT 60
    LABELS hostile cli)
target_compile_definitions(hostile_cli_test PRIVATE OMPL_PUSHR_PUSHR_EXECUTABLE="$<TARGET_FILE:pushr>")
add_dependencies(hostile_cli_test pushr)

ompl_pushr_add_test(hostile_io_test SOURCES HostileIoTest.cpp DEPENDS ompl_pushr::io TIMEOUT 60 LABELS hostile)

find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
ompl_pushr_add_test(hostile_library_test
    SOURCES HostileLibraryTest.cpp
    DEPENDS ompl_pushr::io ompl_pushr::pipeline Boost::program_options
    TIMEOUT 120
    LABELS hostile)
target_include_directories(hostile_library_test PRIVATE ${PROJECT_SOURCE_DIR}/ompl_pushr/apps/pushr)
