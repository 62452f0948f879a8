# One folder of GoogleTest suites per component; each registers its tests with CTest.
foreach(area repository state_spaces validity scenario plan multirobot clcbs assignment control sim pipeline ablation io cli slurm hostile install benchmarks hw_bridge)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
        add_subdirectory(${area})
    endif()
endforeach()
