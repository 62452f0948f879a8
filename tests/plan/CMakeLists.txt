ompl_pushr_add_test(plan_validator_test SOURCES plan_validator_test.cpp DEPENDS ompl_pushr::plan ompl::ompl)
