# Catch2 v2 tests under CTest. One executable per area; catch_main.cpp is compiled once.
find_package(Catch2 2.13 REQUIRED)
include(Catch)

add_library(roughsphere_catch_main STATIC catch_main.cpp)
target_link_libraries(roughsphere_catch_main PUBLIC Catch2::Catch2)

# roughsphere_add_test(<name> SOURCES <files...> LIBS <targets...>)
function(roughsphere_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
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
add_dependencies(test_cli roughsphere)
roughsphere_add_test(test_reports SOURCES reports/test_gates.cpp reports/test_html.cpp LIBS roughsphere::reports)

# The full numerical model (issue 3).
roughsphere_add_test(test_full_model
  SOURCES model/test_full_influence.cpp model/test_full_laws.cpp model/test_full_solver.cpp
          model/test_full_hard_cases.cpp model/test_full_sweep.cpp model/test_full_paper_claims.cpp
  LIBS roughsphere::model)
roughsphere_add_test(test_cli_full SOURCES cli/test_cli_full.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_full roughsphere)
