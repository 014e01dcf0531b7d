# The one executable, `roughsphere`, with subcommands. Its JSON output is the contract.
add_library(roughsphere_cli_lib STATIC
  contact_options.cpp
  solution_summary.cpp
  solve_command.cpp
  uncertainty_options.cpp
  uncertainty_output.cpp
  full_model_options.cpp
  profile_csv.cpp
  datasets_command.cpp
  datasets_summary.cpp
  coefficients_file.cpp
  fit_points_csv.cpp
  fit_points_source.cpp
  fit_report_output.cpp
  fit_command.cpp
  fit_extended.cpp
  grid_axis.cpp
  sweep_command.cpp
  report_command.cpp
  scene_command.cpp
  output_options.cpp
  run_roughsphere.cpp
)
target_include_directories(roughsphere_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(roughsphere_cli_lib
  PUBLIC roughsphere::model roughsphere::units roughsphere::fitting CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE roughsphere_warnings)
# `roughsphere datasets`: the store, the default data folder and the version stamped on generated sets.
target_link_libraries(roughsphere_cli_lib PUBLIC roughsphere::datasets roughsphere::validation roughsphere::reports roughsphere::scenes)
# `roughsphere solve --batch`: a table of contacts (issue 16). Outside the unity batches, so that
# they keep their files (a file added to them moves others between batches).
target_sources(roughsphere_cli_lib PRIVATE solve_batch_command.cpp)
set_source_files_properties(solve_batch_command.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(roughsphere_cli_lib PUBLIC roughsphere::batch)

add_executable(roughsphere main.cpp)
target_link_libraries(roughsphere PRIVATE roughsphere_cli_lib roughsphere_warnings)

# The git commit recorded in coefficients files (roughsphere/build_info.hpp, build_info.cpp.in), taken at configure
# time; "unknown" outside a git checkout. Re-configure when HEAD moves so it follows commits.
find_package(Git QUIET)
set(ROUGHSPHERE_GIT_COMMIT "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse HEAD
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    OUTPUT_VARIABLE _rs_commit OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE _rs_rc ERROR_QUIET)
  if(_rs_rc EQUAL 0 AND _rs_commit)
    set(ROUGHSPHERE_GIT_COMMIT "${_rs_commit}")
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --absolute-git-dir
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
      OUTPUT_VARIABLE _rs_git_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    foreach(_rs_file HEAD logs/HEAD)
      if(EXISTS "${_rs_git_dir}/${_rs_file}")
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_rs_git_dir}/${_rs_file}")
      endif()
    endforeach()
  endif()
endif()
configure_file(build_info.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp @ONLY)
target_sources(roughsphere_cli_lib PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)

# CLI11 (header-only) costs about 6 s of compile time in every file that includes it: it defines
# its validators as objects in its headers. The command files are compiled as two unity batches,
# so it is compiled twice instead of once per command (about 45 s less per build on 2 cores).
set_target_properties(roughsphere_cli_lib PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 9)
