# A project outside coopdyn that finds the installed package, as a user's would: the program of
# examples/cpp, built with whatever CMAKE_CXX_FLAGS the consumer test gives (tests/consumers.sh).
cmake_minimum_required(VERSION 3.22)
project(coopdyn_consumer CXX)
find_package(coopdyn 0.1 REQUIRED)
message(STATUS "coopdyn ${coopdyn_VERSION}")
add_executable(consumer ${CMAKE_CURRENT_LIST_DIR}/../../examples/cpp/urdf_dynamics.cpp)
target_link_libraries(consumer PRIVATE coopdyn::coopdyn)
