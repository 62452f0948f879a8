# Installs this build tree into a temporary prefix, then builds and runs a downstream project that
# only knows find_package(ompl_pushr). Runs in the build tree and removes what it creates.
add_test(NAME install.consumer
    COMMAND ${CMAKE_COMMAND}
        -DOMPL_PUSHR_BUILD_DIR=${PROJECT_BINARY_DIR}
        -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
        -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-consumer
        -DGENERATOR=${CMAKE_GENERATOR}
        -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
        -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/RunConsumerTest.cmake)
set_tests_properties(install.consumer PROPERTIES TIMEOUT 600 LABELS install)
