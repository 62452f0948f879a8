ompl_pushr_add_test(plan_validator_test SOURCES plan_validator_test.cpp DEPENDS ompl_pushr::plan ompl::ompl)
ompl_pushr_add_test(plan_checker_test SOURCES plan_checker_test.cpp DEPENDS ompl_pushr::plan)
ompl_pushr_add_test(plan_checker_scenarios_test SOURCES plan_checker_scenarios_test.cpp
    DEPENDS ompl_pushr::pipeline ompl_pushr::io LABELS pipeline)
