# cmake -P script behind the install.consumer test (see CMakeLists.txt for its variables).
# 1. cmake --install the build tree into WORK_DIR/prefix;
# 2. configure and build consumer/ against that prefix alone;
# 3. run the consumer on an installed scenario, and the installed pushr binary;
# 4. remove WORK_DIR whatever happened.
foreach(variable OMPL_PUSHR_BUILD_DIR CONSUMER_SOURCE_DIR WORK_DIR GENERATOR)
    if(NOT DEFINED ${variable})
        message(FATAL_ERROR "RunConsumerTest.cmake: ${variable} is not set")
    endif()
endforeach()

set(prefix ${WORK_DIR}/prefix)
set(consumer_build ${WORK_DIR}/consumer-build)

function(fail_and_clean_up text)
    file(REMOVE_RECURSE ${WORK_DIR})
    message(FATAL_ERROR "${text}")
endfunction()

# Runs a command; on failure cleans up and fails with its output.
function(step name)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT result EQUAL 0)
        fail_and_clean_up("${name} failed (${result}):\n${out}\n${err}")
    endif()
    set(step_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

step("install" ${CMAKE_COMMAND} --install ${OMPL_PUSHR_BUILD_DIR} --prefix ${prefix})
if(NOT EXISTS ${prefix}/share/ompl_pushr/scenarios/ex3.yaml)
    fail_and_clean_up("install did not put the bundled scenarios in share/ompl_pushr/scenarios")
endif()
file(GLOB_RECURSE config_files ${prefix}/*/ompl_pushrConfig.cmake)
if(NOT config_files)
    fail_and_clean_up("install did not produce ompl_pushrConfig.cmake")
endif()

set(configure_arguments -S ${CONSUMER_SOURCE_DIR} -B ${consumer_build} -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=${BUILD_TYPE})
if(CXX_COMPILER)
    list(APPEND configure_arguments -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
endif()
step("consumer configure" ${CMAKE_COMMAND} ${configure_arguments})
step("consumer build" ${CMAKE_COMMAND} --build ${consumer_build})

step("consumer run" ${consumer_build}/consumer ${prefix}/share/ompl_pushr/scenarios/ex3.yaml)
message(STATUS "consumer: ${step_output}")
if(NOT step_output MATCHES "consumer ok")
    fail_and_clean_up("consumer printed no 'consumer ok':\n${step_output}")
endif()

# The installed CLI must find its libraries without LD_LIBRARY_PATH (install RPATH).
step("installed pushr" ${prefix}/bin/pushr validate ${prefix}/share/ompl_pushr/scenarios/ex9.yaml)
if(NOT step_output MATCHES "valid: 3 robots, 4 blocks")
    fail_and_clean_up("installed pushr validate printed:\n${step_output}")
endif()

file(REMOVE_RECURSE ${WORK_DIR})
