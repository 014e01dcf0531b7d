cmake_minimum_required(VERSION 3.20)
project(roughsphere VERSION 0.2.0 LANGUAGES CXX
  DESCRIPTION "Smooth elastic sphere on a rough flat: Hertz, the compact model, the full numerical model")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" ROUGHSPHERE_TOP_LEVEL)
option(ROUGHSPHERE_BUILD_TESTS "Build the Catch2 test suite" ${ROUGHSPHERE_TOP_LEVEL})
option(ROUGHSPHERE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${ROUGHSPHERE_TOP_LEVEL})
# The Eigen-only model library alone: no other dependency is looked for, nothing else is built.
option(ROUGHSPHERE_MODEL_ONLY "Configure and build the model library alone (needs only Eigen)" OFF)
# The Python module (python/): needs pybind11-dev and python3-numpy (scripts/setup.sh). Not in
# sanitizer builds: an instrumented module cannot be loaded into the uninstrumented interpreter.
if(ROUGHSPHERE_SANITIZE OR ROUGHSPHERE_FUZZ)
  set(_roughsphere_python_default OFF)
else()
  set(_roughsphere_python_default ON)
endif()
option(ROUGHSPHERE_PYTHON "Build the Python module roughsphere (pybind11)" ${_roughsphere_python_default})
option(ROUGHSPHERE_FUZZ "Build the libFuzzer harnesses in fuzz/ (needs clang; implies address,undefined)" OFF)
set(ROUGHSPHERE_SANITIZE "" CACHE STRING "Sanitizers to build with: '', 'address,undefined' or 'thread'")

# The fuzzers need AddressSanitizer to see memory errors; one clang build with
# -DROUGHSPHERE_FUZZ=ON therefore serves both the sanitized test suite and the fuzzers.
if(ROUGHSPHERE_FUZZ AND NOT ROUGHSPHERE_SANITIZE)
  set(ROUGHSPHERE_SANITIZE "address,undefined")
endif()
if(ROUGHSPHERE_SANITIZE)
  # -fno-sanitize-recover: an undefined-behaviour report fails the test instead of scrolling by.
  # -gline-tables-only (clang) or -g1 (GCC): file:line in the reports at a fraction of the cost of
  # full debug info.
  add_compile_options(-fsanitize=${ROUGHSPHERE_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer $<IF:$<CXX_COMPILER_ID:Clang>,-gline-tables-only,-g1>)
  add_link_options(-fsanitize=${ROUGHSPHERE_SANITIZE})
endif()
if(ROUGHSPHERE_FUZZ)
  # Coverage instrumentation in every library, so the fuzzer sees into the code it feeds; only the
  # harnesses link libFuzzer's main (fuzz/CMakeLists.txt).
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ROUGHSPHERE_FUZZ needs clang: configure with CC=clang CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Project-wide warnings, applied to our own targets only.
add_library(roughsphere_warnings INTERFACE)
target_compile_options(roughsphere_warnings INTERFACE
  "$<BUILD_INTERFACE:-Wall;-Wextra;-Wpedantic;-Wshadow;-Wconversion;-Wno-sign-conversion>")
# Install rules and the exported package: roughsphere_install_component() (issue 17).
include(cmake/roughsphere_package.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
add_subdirectory(model)
if(ROUGHSPHERE_MODEL_ONLY)
  roughsphere_install_package()
  return()
endif()

find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
enable_language(C)  # FindHDF5 probes its C component with the C compiler
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(toml11 REQUIRED)
find_package(Ceres 2.1 REQUIRED)

add_subdirectory(units)
add_subdirectory(datasets)
add_subdirectory(validation)
add_subdirectory(fitting)
add_subdirectory(reports)
add_subdirectory(scenes)
add_subdirectory(batch)
add_subdirectory(cli)
if(ROUGHSPHERE_PYTHON)
  add_subdirectory(python)
endif()

# The executable and the shipped data, in one folder (datasets/shipped_data.hpp finds it from
# <exe>/../share/roughsphere): the data-set files, sweep and gates, the materials table and the
# envelope data, and the example scene and import files.
install(TARGETS roughsphere RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY datasets/data/ DESTINATION ${ROUGHSPHERE_DATA_INSTALL_DIR})
install(FILES scenes/materials.toml scenes/envelope.json DESTINATION ${ROUGHSPHERE_DATA_INSTALL_DIR})
install(DIRECTORY scenes/examples/ DESTINATION ${ROUGHSPHERE_DATA_INSTALL_DIR}/examples/scenes)
install(DIRECTORY datasets/examples/ DESTINATION ${ROUGHSPHERE_DATA_INSTALL_DIR}/examples/import)
install(DIRECTORY examples/consumer/ DESTINATION ${ROUGHSPHERE_DATA_INSTALL_DIR}/examples/consumer)  # the C++ package example the README builds
roughsphere_install_package()

if(ROUGHSPHERE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ROUGHSPHERE_FUZZ)
  add_subdirectory(fuzz)
endif()
if(ROUGHSPHERE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
