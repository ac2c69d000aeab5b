find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)

# Pairs benchmarks named "<peer>/<operation>" and "coopdyn/<operation>" and prints their ratio.
add_library(coopdyn_bench_support STATIC ratio_reporter.cpp)
target_include_directories(coopdyn_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(coopdyn_bench_support PUBLIC benchmark::benchmark)

add_executable(bench_single_robot bench_single_robot.cpp)
target_include_directories(bench_single_robot PRIVATE ${PROJECT_SOURCE_DIR}/tests ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(bench_single_robot PRIVATE coopdyn::coopdyn coopdyn_bench_support coopdyn_test_support
                      ${orocos_kdl_LIBRARIES})

add_executable(bench_cooperative bench_cooperative.cpp)
target_include_directories(bench_cooperative PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_cooperative PRIVATE coopdyn::coopdyn coopdyn_bench_support coopdyn_test_support)

add_executable(bench_distribution bench_distribution.cpp)
target_include_directories(bench_distribution PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_distribution PRIVATE coopdyn::coopdyn coopdyn_bench_support coopdyn_test_support)
