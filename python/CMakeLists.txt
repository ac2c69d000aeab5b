# The Python package `coopdyn`: the extension module _coopdyn (pybind11) and the pure-Python
# layer beside it, assembled in <build>/python/coopdyn so that PYTHONPATH=<build>/python imports it.
set(Python_EXECUTABLE ${COOPDYN_PYTHON})
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)

# No link-time optimization (NO_EXTRAS): it doubled the build for nothing measurable. The
# binding files are compiled at -O1 — their code runs once per call, not per operation — but for
# the two files the per-call cost lives in: the arrays' checks and the fast calls.
pybind11_add_module(_coopdyn NO_EXTRAS
  src/module.cpp src/arrays.cpp src/bind_model.cpp src/bind_algorithms.cpp src/bind_cooperative.cpp
  src/bind_distribution.cpp src/bind_mobility.cpp src/bind_scenarios.cpp src/fast_calls.cpp src/bind_benchmark.cpp)
target_link_libraries(_coopdyn PRIVATE coopdyn::coopdyn Python::NumPy)
set_source_files_properties(src/module.cpp src/bind_model.cpp src/bind_algorithms.cpp src/bind_cooperative.cpp
                            src/bind_distribution.cpp src/bind_mobility.cpp src/bind_scenarios.cpp src/bind_benchmark.cpp
                            PROPERTIES COMPILE_OPTIONS -O1)
target_compile_options(_coopdyn PRIVATE ${COOPDYN_WARNINGS})
target_compile_definitions(_coopdyn PRIVATE COOPDYN_VERSION_STRING="${PROJECT_VERSION}")
set(package_dir ${PROJECT_BINARY_DIR}/python/coopdyn)
set_target_properties(_coopdyn PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The pure-Python files, copied beside the extension at every build.
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/coopdyn/*)
add_custom_target(coopdyn_python_files ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${package_dir}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${package_files} ${package_dir}
  DEPENDS ${package_files} COMMENT "Python package files")
add_dependencies(_coopdyn coopdyn_python_files)

if(COOPDYN_BUILD_TESTS)
  # The C++ results the bindings are checked against, from the library's API directly.
  add_executable(coopdyn_python_reference tests/reference_values.cpp)
  target_link_libraries(coopdyn_python_reference PRIVATE coopdyn::coopdyn nlohmann_json::nlohmann_json)
  add_dependencies(_coopdyn coopdyn_python_reference)
  add_test(NAME Python.Tests
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(Python.Tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;COOPDYN_BINARY=$<TARGET_FILE:coopdyn>;COOPDYN_PYTHON_REFERENCE=$<TARGET_FILE:coopdyn_python_reference>;COOPDYN_SOURCE=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 600)
endif()
