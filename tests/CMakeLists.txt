find_package(GTest REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(mujoco REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
include(GoogleTest)
# The tests' own code at -O1 (the library they test keeps its flags): two to three minutes less of
# CI on two cores, and no result the tests compare changes.
add_compile_options($<$<CONFIG:Release>:-O1>)

# Test support: random URDF generation and KDL chains built independently of coopdyn's builders.
add_library(coopdyn_test_support STATIC support/test_robots.cpp support/kdl_oracle.cpp
            support/cooperative_fixtures.cpp support/mujoco_oracle.cpp support/ipopt_qp.cpp)
target_include_directories(coopdyn_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(coopdyn_test_support PUBLIC coopdyn::coopdyn ${orocos_kdl_LIBRARIES} urdfdom::urdfdom_model
                      mujoco::mujoco PkgConfig::IPOPT
                      GTest::gtest)
# Debian's KDL is built for generic x86-64, with Eigen's alignment at 16 bytes: coopdyn's own
# definitions (COOPDYN_EIGEN_ABI in the top CMakeLists.txt) keep both sides there.

# One precompiled header for the tests: coopdyn.hpp and GoogleTest are parsed once, not once per
# test file (20–30 s each). A test with flags of its own (COOPDYN_BINARY, C++17) builds without it.
add_library(coopdyn_test_pch OBJECT support/precompiled.cpp)
target_link_libraries(coopdyn_test_pch PRIVATE coopdyn_test_support GTest::gtest)
target_compile_options(coopdyn_test_pch PRIVATE ${COOPDYN_WARNINGS})
target_compile_definitions(coopdyn_test_pch PRIVATE COOPDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_precompile_headers(coopdyn_test_pch PRIVATE <gtest/gtest.h> <coopdyn/coopdyn.hpp>)

function(coopdyn_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE coopdyn_test_support GTest::gtest_main ${ARGN})
  target_compile_options(${name} PRIVATE ${COOPDYN_WARNINGS})
  target_compile_definitions(${name} PRIVATE COOPDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()
function(coopdyn_test_with_shared_header name)
  coopdyn_test(${name} ${ARGN})
  target_precompile_headers(${name} REUSE_FROM coopdyn_test_pch)
endfunction()

coopdyn_test_with_shared_header(test_spatial)
coopdyn_test_with_shared_header(test_single_robot_vs_kdl)
coopdyn_test_with_shared_header(test_single_robot_physics)
coopdyn_test_with_shared_header(test_robot_model_input)
coopdyn_test_with_shared_header(test_inverse_kinematics)
coopdyn_test_with_shared_header(test_cooperative_dynamics)
coopdyn_test_with_shared_header(test_cooperative_vs_mujoco)
coopdyn_test_with_shared_header(test_simulation)
coopdyn_test_with_shared_header(test_time_loop nlohmann_json::nlohmann_json)
coopdyn_test_with_shared_header(test_control)
coopdyn_test_with_shared_header(test_passive_joint_control)
coopdyn_test_with_shared_header(test_surface)
coopdyn_test_with_shared_header(test_parallel_platform)
coopdyn_test_with_shared_header(test_task_kinematics)
coopdyn_test_with_shared_header(test_general_contacts)
coopdyn_test_with_shared_header(test_scenario)
coopdyn_test(test_cli nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE COOPDYN_BINARY="$<TARGET_FILE:coopdyn>")
add_dependencies(test_cli coopdyn)
coopdyn_test(test_tasks_from_cpp nlohmann_json::nlohmann_json)
target_compile_definitions(test_tasks_from_cpp PRIVATE COOPDYN_BINARY="$<TARGET_FILE:coopdyn>")
add_dependencies(test_tasks_from_cpp coopdyn)
coopdyn_test(test_report nlohmann_json::nlohmann_json)
target_compile_definitions(test_report PRIVATE COOPDYN_BINARY="$<TARGET_FILE:coopdyn>")
add_dependencies(test_report coopdyn)

# Simbody as the exact oracle for closed chains in motion (built without NDEBUG, see above).
find_package(Simbody REQUIRED)
coopdyn_test(test_cooperative_vs_simbody ${Simbody_LIBRARIES})
target_include_directories(test_cooperative_vs_simbody SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_compile_options(test_cooperative_vs_simbody PRIVATE -UNDEBUG -Wno-shadow -Wno-pedantic -Wno-unused-parameter -Wno-array-bounds)
# Simbody's headers do not compile as C++20 (ambiguous rewritten comparisons); coopdyn's public
# headers need only C++17.
set_target_properties(test_cooperative_vs_simbody PROPERTIES CXX_STANDARD 17)
# The allocation counters replace operator new, as AddressSanitizer does: not in a sanitized build.
if(NOT COOPDYN_SANITIZED)
  coopdyn_test_with_shared_header(test_allocation_free)
  # Its operator new is malloc and its operator delete free: GCC at -O1 takes the pair for a mismatch.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(test_allocation_free PRIVATE -Wno-mismatched-new-delete)
  endif()
endif()
coopdyn_test_with_shared_header(test_dense_qp)
coopdyn_test_with_shared_header(test_load_distribution)
coopdyn_test_with_shared_header(test_mobility)

# One Eigen configuration in the algorithms library (src/common/scalar_eigen.hpp).
add_test(NAME Build.OneEigenConfigurationPerLibrary
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_eigen_configuration.cmake)
