# The validation layer (issue 14, Design): a data set's points become contacts, model values and
# per-point comparisons (S, D, E and every standard uncertainty: u_D, u_input, u_num, u_val), and
# per set and pooled the ASME V&V 20 statistics. Used by the report, fit, `datasets` and the
# generator's truth models. Data flows datasets -> model -> validation -> fitting/reports.
add_library(roughsphere_validation
  src/set_contact.cpp
  src/truth_models.cpp
  src/input_problem.cpp
  src/point_comparison.cpp
  src/validation_statistics.cpp
)
add_library(roughsphere::validation ALIAS roughsphere_validation)
target_include_directories(roughsphere_validation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(roughsphere_validation
  PUBLIC roughsphere::model roughsphere::datasets
  PRIVATE roughsphere_warnings)
target_compile_features(roughsphere_validation PUBLIC cxx_std_17)
roughsphere_install_component(validation TARGETS roughsphere_validation COMPONENTS model datasets)
