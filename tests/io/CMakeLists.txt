ompl_pushr_add_test(clcbs_instance_format_test SOURCES clcbs_instance_format_test.cpp DEPENDS ompl_pushr::io ompl::ompl yaml-cpp)
