# Catch2 v2 tests under CTest. One executable per area; catch_main.cpp is compiled once.
find_package(Catch2 2.13 REQUIRED)
include(Catch)

add_library(roughsphere_catch_main STATIC catch_main.cpp)
target_link_libraries(roughsphere_catch_main PUBLIC Catch2::Catch2)

# roughsphere_add_test(<name> SOURCES <files...> LIBS <targets...>)
function(roughsphere_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  # A test whose sources are not in the tree (yet) is skipped with a warning instead of breaking
  # the configure step for every other test.
  foreach(src IN LISTS T_SOURCES)
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${src})
      message(WARNING "roughsphere_add_test(${name}): ${src} is missing; ${name} is not built")
      return()
    endif()
  endforeach()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE roughsphere_catch_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    ROUGHSPHERE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ROUGHSPHERE_CLI="$<TARGET_FILE:roughsphere>")
  catch_discover_tests(${name} PROPERTIES TIMEOUT 300)
endfunction()

roughsphere_add_test(test_units SOURCES units/test_units.cpp LIBS roughsphere::units)
roughsphere_add_test(test_model_foundation
  SOURCES model/test_contact.cpp model/test_hertz.cpp model/test_compact.cpp
          model/test_bulk_deformation.cpp model/test_elliptic.cpp
  LIBS roughsphere::model)
roughsphere_add_test(test_cli SOURCES cli/test_cli_solve.cpp cli/run_cli.cpp LIBS nlohmann_json::nlohmann_json)
if(TARGET test_cli)
  add_dependencies(test_cli roughsphere)
endif()
roughsphere_add_test(test_datasets
  SOURCES datasets/test_store.cpp datasets/test_h5dump.cpp datasets/test_sweep_table.cpp
          datasets/test_import.cpp datasets/test_generator.cpp datasets/test_isolated_read.cpp
          datasets/test_shipped_files.cpp
  LIBS roughsphere::datasets roughsphere_hdf5)
roughsphere_add_test(test_cli_datasets SOURCES cli/test_cli_datasets.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_datasets roughsphere)
