# A project outside coopdyn that finds the installed package: the install/export test.
cmake_minimum_required(VERSION 3.22)
project(coopdyn_consumer CXX)
find_package(coopdyn REQUIRED)
add_executable(consumer ${CMAKE_CURRENT_LIST_DIR}/../../examples/cpp/urdf_dynamics.cpp)
target_link_libraries(consumer PRIVATE coopdyn::coopdyn)
