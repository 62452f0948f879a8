# Smoke tests of the ompl::tools::Benchmark programs: tiny settings, the logs become a Planner Arena
# database (scripts/benchmark_database.py, Debian's ompl_benchmark_statistics), checked with sqlite3.
if(NOT OMPL_PUSHR_BUILD_BENCHMARKS)
    return()
endif()
# ecbs_ta_suite's --param: a declared parameter reaches the solver, a bad one is refused with exit code 2
# and a message naming it, before any instance runs.
add_test(NAME benchmarks.ecbs_ta_suite_params
    COMMAND $<TARGET_FILE:ecbs_ta_suite> --filter u_map_8by8_obst12_agents19_ex0 --w 1.1 --param repair_after=1
        --param improvement_sweeps=0 --param improvement_iterations=0 --verbose)
set_tests_properties(benchmarks.ecbs_ta_suite_params PROPERTIES TIMEOUT 60 LABELS benchmarks
    PASS_REGULAR_EXPRESSION "repair_after' is now: '1'.*solved 1/1")
foreach(_bad "improvement_sweeps=-1" "repair_after=abc" "no_such_parameter=1" "suboptimality=1.1" "repair_after")
    string(MAKE_C_IDENTIFIER "${_bad}" _name)
    add_test(NAME benchmarks.ecbs_ta_suite_refuses_${_name}
        COMMAND sh -c "out=$(\"$0\" --filter u_map_8by8_obst12_agents5_ex0 --param \"$1\" 2>&1); rc=$?; \
echo \"$out\"; test $rc -eq 2 && echo \"$out\" | head -1 | grep -qF -- \"--param $1\""
            $<TARGET_FILE:ecbs_ta_suite> "${_bad}")
    set_tests_properties(benchmarks.ecbs_ta_suite_refuses_${_name} PROPERTIES TIMEOUT 60 LABELS benchmarks)
endforeach()

# The instance generator: seeded (the same seed writes the same files), refuses to overwrite, and its
# instances are solvable ones ecbs_ta_suite reads.
add_test(NAME benchmarks.ecbs_ta_generate
    COMMAND sh -c "set -e; d=$(mktemp -d); trap 'rm -rf \"$d\"' EXIT; \
\"$0\" \"$d/a\" --count 3 --seed 5 --agents 20; \"$0\" \"$d/b\" --count 3 --seed 5 --agents 20; \
diff -r \"$d/a\" \"$d/b\"; if \"$0\" \"$d/a\" --count 1 --seed 5 --agents 20 2>/dev/null; then exit 1; fi; \
\"$1\" \"$d/a\" --w 1.3 --time-limit 30 2>&1 | grep -q 'solved 3/3'"
        ${PROJECT_SOURCE_DIR}/scripts/ecbs_ta_generate.py $<TARGET_FILE:ecbs_ta_suite>)
set_tests_properties(benchmarks.ecbs_ta_generate PROPERTIES TIMEOUT 120 LABELS benchmarks)

find_program(OMPL_PUSHR_BENCHMARK_STATISTICS ompl_benchmark_statistics)
if(NOT OMPL_PUSHR_BENCHMARK_STATISTICS)
    message(WARNING "ompl_benchmark_statistics (Debian's ompl-demos) not found: no benchmark database tests")
    return()
endif()
set(_smoke ${CMAKE_CURRENT_SOURCE_DIR}/benchmark_smoke_test.py --database-script
    ${PROJECT_SOURCE_DIR}/scripts/benchmark_database.py)

# One push of ex1 (forward only, so PRMstar is refused and left out) and one back-off approach of ex9
# (reverse allowed: PRMstar runs).
add_test(NAME benchmarks.single_robot_push_database
    COMMAND ${_smoke} --program $<TARGET_FILE:single_robot_push_benchmark>
        --planners RRTConnect,KPIECE1,PRMstar --experiments 2
        --columns time,status,solved,correct_solution,checker_verdict,checker_violations
        -- --runs 2 --time-limit 0.5 --jobs 2 --planners RRTConnect KPIECE1 PRMstar
        --filter "^(ex1_round1_push_robot1|ex9_round2_approach_robot1)$")

# One push of ex6 (Prioritized finds it infeasible) and one CL-CBS instance of five cars; CLCBS with and without batching, the
# prioritized planner and a stock planner as a centralised baseline.
add_test(NAME benchmarks.multi_robot_database
    COMMAND ${_smoke} --program $<TARGET_FILE:multi_robot_benchmark>
        "--planners" "CLCBS[batch_size=0],CLCBS[batch_size=2],Prioritized,RRTConnect" --experiments 2
        --columns time,status,makespan,flowtime,conflicts,high_level_expansions,infeasible,checker_verdict
        -- --runs 2 --time-limit 0.5 --jobs 2 --planners CLCBS:batch_size=0 CLCBS:batch_size=2 Prioritized RRTConnect
        --instance-filter "map50by50/agents5/empty/.*_ex0[.]yaml$"
        --filter "^(ex6_round1_push|map_50by50_obst0_agents5_ex0)$")
set_tests_properties(benchmarks.single_robot_push_database benchmarks.multi_robot_database
    PROPERTIES TIMEOUT 120 LABELS benchmarks)
