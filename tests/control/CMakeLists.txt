ompl_pushr_add_test(test_control_library
    SOURCES ControlLibraryTest.cpp
    DEPENDS ompl_pushr::control)
ompl_pushr_add_test(test_tracking_mpc
    SOURCES TrackingMPCTest.cpp
    DEPENDS ompl_pushr::control)
ompl_pushr_add_test(test_mpc_parameters_yaml
    SOURCES MPCParametersYamlTest.cpp
    DEPENDS ompl_pushr::io)
