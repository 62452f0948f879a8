ompl_pushr_add_test(cli_tests
    SOURCES
        ValidateCommandTest.cpp
    DEPENDS
        nlohmann_json::nlohmann_json
    LABELS cli)
# The tests run build/bin/pushr as a subprocess.
add_dependencies(cli_tests pushr)
ompl_pushr_add_test(clcbs_cli_test SOURCES clcbs_cli_test.cpp DEPENDS nlohmann_json::nlohmann_json yaml-cpp LABELS cli)
add_dependencies(clcbs_cli_test pushr)
ompl_pushr_add_test(pipeline_cli_test SOURCES pipeline_cli_test.cpp DEPENDS nlohmann_json::nlohmann_json LABELS cli)
add_dependencies(pipeline_cli_test pushr)
ompl_pushr_add_test(assign_cli_test SOURCES assign_cli_test.cpp DEPENDS nlohmann_json::nlohmann_json yaml-cpp LABELS cli)
add_dependencies(assign_cli_test pushr)
ompl_pushr_add_test(check_cli_test SOURCES check_cli_test.cpp DEPENDS nlohmann_json::nlohmann_json LABELS cli)
add_dependencies(check_cli_test pushr)
ompl_pushr_add_test(ablation_cli_test SOURCES ablation_cli_test.cpp DEPENDS nlohmann_json::nlohmann_json LABELS cli)
add_dependencies(ablation_cli_test pushr)
