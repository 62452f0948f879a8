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
ompl_pushr_add_test(clcbs_csdo_cli_test SOURCES clcbs_csdo_cli_test.cpp DEPENDS nlohmann_json::nlohmann_json yaml-cpp LABELS cli)
add_dependencies(clcbs_csdo_cli_test pushr)
ompl_pushr_add_test(pipeline_cli_test SOURCES pipeline_cli_test.cpp DEPENDS nlohmann_json::nlohmann_json LABELS cli)
add_dependencies(pipeline_cli_test pushr)
ompl_pushr_add_test(assign_cli_test SOURCES assign_cli_test.cpp DEPENDS nlohmann_json::nlohmann_json yaml-cpp LABELS cli)
add_dependencies(assign_cli_test pushr)
ompl_pushr_add_test(check_cli_test SOURCES check_cli_test.cpp DEPENDS nlohmann_json::nlohmann_json LABELS cli)
add_dependencies(check_cli_test pushr)
ompl_pushr_add_test(generate_cli_test SOURCES generate_cli_test.cpp DEPENDS nlohmann_json::nlohmann_json LABELS cli)
add_dependencies(generate_cli_test pushr)
if(TARGET pushr_stress)
    # The stress benchmark's smoke test: two tiny generated scenarios, one trial each, the CSVs' shape.
    ompl_pushr_add_test(stress_smoke_test SOURCES stress_smoke_test.cpp LABELS cli)
    add_dependencies(stress_smoke_test pushr_stress)
endif()
ompl_pushr_add_test(ablation_cli_test SOURCES ablation_cli_test.cpp DEPENDS nlohmann_json::nlohmann_json LABELS cli)
add_dependencies(ablation_cli_test pushr)
