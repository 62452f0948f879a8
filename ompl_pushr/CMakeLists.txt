# The core library, one shared library per area so that each area's job (and dependencies) stays
# visible. Data flows one way: scenario -> assignment -> multirobot planning -> plan -> control ->
# sim; io and the pushr CLI sit on top and are the only places that touch files.
set(OMPL_PUSHR_CORE_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)
foreach(area plan scenario multirobot assignment control sim pipeline ablation io)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${area}/CMakeLists.txt)
        add_subdirectory(src/${area})
    endif()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/apps/pushr/CMakeLists.txt)
    add_subdirectory(apps/pushr)
endif()
