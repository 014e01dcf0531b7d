# Catch2 v2 tests under CTest. One executable per area; catch_main.cpp is compiled once.
find_package(Catch2 2.13 REQUIRED)
include(Catch)

add_library(roughsphere_catch_main STATIC catch_main.cpp)
target_link_libraries(roughsphere_catch_main PUBLIC Catch2::Catch2)
# Catch2's runner (its whole implementation, the slowest file to compile) is not what the tests
# measure: built without optimisation it compiles in half the time. Test code keeps the build's flags.
target_compile_options(roughsphere_catch_main PRIVATE -O0)

# The source tree and the CLI under test (test_paths.hpp). Only this file holds the clone's
# absolute paths, so the test objects are the same in every clone (ccache reuses them in CI).
add_library(roughsphere_test_paths STATIC test_paths.cpp)
target_compile_definitions(roughsphere_test_paths PRIVATE
  ROUGHSPHERE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ROUGHSPHERE_CLI="$<TARGET_FILE:roughsphere>")

# roughsphere_add_test(<name> SOURCES <files...> LIBS <targets...>)
function(roughsphere_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE roughsphere_catch_main roughsphere_test_paths ${T_LIBS})
  catch_discover_tests(${name} PROPERTIES TIMEOUT 300)
endfunction()

roughsphere_add_test(test_units SOURCES units/test_units.cpp units/test_uncertainty_text.cpp LIBS roughsphere::units)
roughsphere_add_test(test_model_foundation
  SOURCES model/test_contact.cpp model/test_hertz.cpp model/test_compact.cpp
          model/test_bulk_deformation.cpp model/test_elliptic.cpp model/test_input_limits.cpp
  LIBS roughsphere::model)
# Input-uncertainty propagation (issue 14); Ceres only to check the Dual numbers against ceres::Jet.
roughsphere_add_test(test_model_uncertainty
  SOURCES model/test_dual.cpp model/test_uncertainty.cpp model/test_grid_convergence.cpp
  LIBS roughsphere::model Ceres::ceres)
roughsphere_add_test(test_cli SOURCES cli/test_cli_solve.cpp cli/test_cli_extended.cpp cli/run_cli.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli roughsphere)
roughsphere_add_test(test_cli_uncertainty SOURCES cli/test_cli_uncertainty.cpp cli/run_cli.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_uncertainty roughsphere)
# `solve --batch` (issue 16): a table of contacts.
roughsphere_add_test(test_cli_batch SOURCES cli/test_cli_batch.cpp cli/run_cli.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_batch roughsphere)
roughsphere_add_test(test_reports SOURCES reports/test_gates.cpp reports/test_html.cpp reports/test_paper_claims.cpp reports/test_validation_section.cpp reports/test_validation_gates.cpp LIBS roughsphere::reports)
# The validation layer (issue 14): data set -> contacts -> per-point comparison -> V&V 20 statistics.
roughsphere_add_test(test_validation
  SOURCES validation/test_set_contact.cpp validation/test_validation_statistics.cpp
          validation/test_point_comparison.cpp
  LIBS roughsphere::validation)

# The full numerical model (issue 3).
roughsphere_add_test(test_full_model
  SOURCES model/test_full_influence.cpp model/test_full_laws.cpp model/test_full_solver.cpp
          model/test_full_hard_cases.cpp model/test_full_sweep.cpp model/test_full_paper_claims.cpp
          model/test_normal_moment_table.cpp
  LIBS roughsphere::model)
# The extended compact model (issue 15).
roughsphere_add_test(test_extended_model SOURCES model/test_extended.cpp LIBS roughsphere::model)
roughsphere_add_test(test_cli_full SOURCES cli/test_cli_full.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_full roughsphere)
roughsphere_add_test(test_datasets
  SOURCES datasets/test_store.cpp datasets/test_h5dump.cpp datasets/test_sweep_table.cpp
          datasets/test_import.cpp datasets/test_generator.cpp datasets/test_isolated_read.cpp
          datasets/test_shipped_files.cpp datasets/test_readme_counts.cpp
          datasets/test_import_provenance.cpp datasets/test_metadata_uncertainty.cpp
          datasets/test_parameter_ranges.cpp
  LIBS roughsphere::datasets roughsphere::model roughsphere_hdf5)
roughsphere_add_test(test_cli_datasets SOURCES cli/test_cli_datasets.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_datasets roughsphere)
# Issue 12: a user's own sets through import, show, export, validate and fit.
roughsphere_add_test(test_cli_import_fit SOURCES cli/test_cli_import_fit.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_import_fit roughsphere)

# --- fitting (issue 5) ---
roughsphere_add_test(test_fitting
  SOURCES fitting/test_fit_exact.cpp fitting/test_fit_degenerate.cpp fitting/test_fit_monte_carlo.cpp
          fitting/test_fit_absolute_sigma.cpp
  LIBS roughsphere::fitting)
roughsphere_add_test(test_fitting_cli
  SOURCES fitting/test_fit_files.cpp fitting/test_fit_cli.cpp fitting/test_fit_extended.cpp cli/run_cli.cpp
  LIBS roughsphere_cli_lib roughsphere::fitting nlohmann_json::nlohmann_json)
add_dependencies(test_fitting_cli roughsphere)
roughsphere_add_test(test_cli_report SOURCES cli/test_cli_report.cpp cli/test_cli_report_own_data.cpp
  cli/test_cli_own_data_review.cpp cli/test_cli_report_validation.cpp cli/run_cli.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_report roughsphere)
# Issue 12's own-data journey, as one scenario (import -> fit -> report -> baseline gate).
roughsphere_add_test(test_cli_journey SOURCES cli/test_cli_own_data_journey.cpp cli/run_cli.cpp
  LIBS nlohmann_json::nlohmann_json fmt::fmt)
add_dependencies(test_cli_journey roughsphere)
roughsphere_add_test(test_cli_fit_hdf5 SOURCES cli/test_cli_fit_hdf5.cpp cli/run_cli.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_fit_hdf5 roughsphere)
roughsphere_add_test(test_cli_shipped_data SOURCES cli/test_cli_shipped_data.cpp cli/run_cli.cpp LIBS)
add_dependencies(test_cli_shipped_data roughsphere)

# --- scenes (issue 7) ---
roughsphere_add_test(test_scenes
  SOURCES scenes/test_scene_parsing.cpp scenes/test_model_selector.cpp scenes/test_outputs_computed.cpp
          scenes/test_automatic_accuracy.cpp scenes/test_run_scene.cpp
          scenes/test_toml_subset.cpp
  LIBS roughsphere::scenes)
roughsphere_add_test(test_cli_scene SOURCES cli/test_cli_scene.cpp cli/run_cli.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_scene roughsphere)
roughsphere_add_test(test_cli_bad_inputs SOURCES cli/test_cli_bad_inputs.cpp cli/run_cli.cpp LIBS)
add_dependencies(test_cli_bad_inputs roughsphere)

# --- hardening (issue 8) ---
roughsphere_add_test(test_cli_permissions SOURCES cli/test_cli_permissions.cpp cli/run_cli.cpp LIBS)
add_dependencies(test_cli_permissions roughsphere)
roughsphere_add_test(test_cli_interrupted SOURCES cli/test_cli_interrupted.cpp cli/file_call_killer.cpp cli/run_cli.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_interrupted roughsphere)
roughsphere_add_test(test_cli_reliability SOURCES cli/test_cli_reliability.cpp cli/run_cli.cpp LIBS)
add_dependencies(test_cli_reliability roughsphere)
roughsphere_add_test(test_cli_determinism SOURCES cli/test_cli_determinism.cpp cli/run_cli.cpp LIBS)
add_dependencies(test_cli_determinism roughsphere)

# In a ThreadSanitizer build (scripts/harden.sh) only the tests of the threaded code are built:
# the parallel sweep, the shared operator cache and the scene runner.
if(ROUGHSPHERE_SANITIZE STREQUAL "thread")
  roughsphere_add_test(test_threads
    SOURCES model/test_full_sweep.cpp model/test_full_influence.cpp scenes/test_run_scene.cpp
    LIBS roughsphere::scenes)
endif()

# --- fuzz harnesses replayed over their corpus and regression inputs (hardening) ---
add_subdirectory(fuzz)

# CLI options that no other test would notice being ignored (issue 18), and the README's example.
roughsphere_add_test(test_cli_options SOURCES cli/test_cli_options.cpp cli/test_cli_option_effects.cpp cli/run_cli.cpp
  LIBS nlohmann_json::nlohmann_json roughsphere::datasets)
add_dependencies(test_cli_options roughsphere)
# Every option of every subcommand is named by some test (scripts/option_audit.py).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME option_audit
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/option_audit.py $<TARGET_FILE:roughsphere> ${PROJECT_SOURCE_DIR})
endif()

# --- the installed package and the consumer project (issue 17) ---
# Not in sanitizer builds: the installed package is the plain build's (a consumer would need the
# sanitizer's link options, which the package does not carry).
if(NOT ROUGHSPHERE_SANITIZE)
  add_subdirectory(package)
endif()
if(ROUGHSPHERE_PYTHON)
  add_subdirectory(python)
endif()
