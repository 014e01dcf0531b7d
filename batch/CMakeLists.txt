# Batches (issue 16): a table of contacts (CSV, units in the header) solved row by row with the
# model each row names, streamed and threaded. `roughsphere solve --batch` prints what this returns.
add_library(roughsphere_batch STATIC
  src/batch_inputs.cpp
  src/batch_row.cpp
  src/run_batch.cpp
)
add_library(roughsphere::batch ALIAS roughsphere_batch)
target_include_directories(roughsphere_batch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# datasets only for its number parsing (number_format.hpp); the CLI writes the output file.
target_link_libraries(roughsphere_batch
  PUBLIC roughsphere::model roughsphere::units
  PRIVATE roughsphere::datasets roughsphere::parameter_ranges Threads::Threads roughsphere_warnings)
