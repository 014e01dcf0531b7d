# The one executable, `roughsphere`, with subcommands. Its JSON output is the contract.
add_library(roughsphere_cli_lib STATIC
  contact_options.cpp
  solution_summary.cpp
  solve_command.cpp
  full_model_options.cpp
  profile_csv.cpp
  datasets_command.cpp
  datasets_summary.cpp
  datasets_truth.cpp
)
target_include_directories(roughsphere_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(roughsphere_cli_lib
  PUBLIC roughsphere::model roughsphere::units CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE roughsphere_warnings)
# `roughsphere datasets`: the store, the default data folder and the version stamped on generated sets.
target_link_libraries(roughsphere_cli_lib PUBLIC roughsphere::datasets)
set_source_files_properties(datasets_command.cpp PROPERTIES COMPILE_DEFINITIONS
  "ROUGHSPHERE_DATA_DIR=\"${PROJECT_SOURCE_DIR}/datasets/data\";ROUGHSPHERE_VERSION=\"${PROJECT_VERSION}\"")

add_executable(roughsphere main.cpp)
target_link_libraries(roughsphere PRIVATE roughsphere_cli_lib roughsphere_warnings)
