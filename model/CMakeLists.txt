# The one table of allowed input ranges (parameter_ranges.hpp): a leaf library with no
# dependencies, shared by the model and the data-set library so both accept the same values
# (the data sets still do not depend on the model's computation).
add_library(roughsphere_parameter_ranges src/parameter_ranges.cpp src/input_limits.cpp)
add_library(roughsphere::parameter_ranges ALIAS roughsphere_parameter_ranges)
target_include_directories(roughsphere_parameter_ranges PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(roughsphere_parameter_ranges PRIVATE roughsphere_warnings)
target_compile_features(roughsphere_parameter_ranges PUBLIC cxx_std_17)
roughsphere_install_component(parameter_ranges TARGETS roughsphere_parameter_ranges)

# The model library: pure computation on parameter structs. Depends on Eigen only: no files, no
# HDF5, no printing.
add_library(roughsphere_model
  src/invalid_input.cpp
  src/contact.cpp
  src/hertz.cpp
  src/groups.cpp
  src/compact.cpp
  src/extended.cpp
  src/bulk_deformation.cpp
  src/radial_grid.cpp
  src/influence_operator.cpp
  src/asperity_law.cpp
  src/cmy_plastic_law.cpp
  src/normal_moments.cpp
  src/normal_moment_quadrature.cpp
  src/greenwood_williamson_law.cpp
  src/full_model.cpp
  src/sweep.cpp
  src/uncertain_inputs.cpp
  src/uncertainty_linear.cpp
  src/uncertainty_monte_carlo.cpp
  src/grid_convergence.cpp
)
add_library(roughsphere::model ALIAS roughsphere_model)
target_include_directories(roughsphere_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(roughsphere_model PUBLIC Eigen3::Eigen Threads::Threads roughsphere::parameter_ranges PRIVATE roughsphere_warnings)
target_compile_features(roughsphere_model PUBLIC cxx_std_17)
roughsphere_install_component(model TARGETS roughsphere_model COMPONENTS parameter_ranges PACKAGES "Eigen3 3.4 NO_MODULE" Threads)

# The generator of model/src/normal_moment_3_2_table.inc (scripts/generate_normal_moment_table.sh):
# built only on demand, from the quadrature alone (the library needs the table it writes).
add_executable(print_normal_moment_table EXCLUDE_FROM_ALL tools/print_normal_moment_table.cpp
               src/normal_moment_quadrature.cpp)
target_include_directories(print_normal_moment_table PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(print_normal_moment_table PRIVATE roughsphere_warnings)
