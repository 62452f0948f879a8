# A downstream project that uses an installed ompl_pushr the way the README tells users to.
cmake_minimum_required(VERSION 3.16)
project(ompl_pushr_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(ompl_pushr REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ompl_pushr::ompl_pushr)
