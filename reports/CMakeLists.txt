# Validation reports: comparisons, accuracy gates, and their JSON / Markdown / JUnit / HTML outputs.
# Plots are drawn by gnuplot (Debian's gnuplot-nox) as SVG.
add_library(roughsphere_reports
  src/comparison.cpp
  src/gates.cpp
  src/writers.cpp
  src/plot.cpp
  src/html.cpp
  src/figures.cpp
  src/envelope.cpp
  src/validation_run.cpp
  src/physics_figures.cpp
  src/paper_claims.cpp
  src/report.cpp
)
add_library(roughsphere::reports ALIAS roughsphere_reports)
target_include_directories(roughsphere_reports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(roughsphere_reports
  PUBLIC roughsphere::model roughsphere::datasets nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt toml11::toml11 roughsphere_warnings)
target_compile_features(roughsphere_reports PUBLIC cxx_std_17)
roughsphere_install_component(reports TARGETS roughsphere_reports COMPONENTS model datasets
  PACKAGES "nlohmann_json 3.10" fmt toml11)
