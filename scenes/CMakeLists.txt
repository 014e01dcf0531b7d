# Scenes: contacts described in TOML, each answered by the cheapest model whose measured error
# bound (the envelope data, envelope.json beside this file) meets its tolerance.
add_library(roughsphere_scenes STATIC
  src/toml_reader.cpp
  src/toml_document.cpp
  src/toml_subset.cpp
  src/materials.cpp
  src/outputs.cpp
  src/scene.cpp
  src/error_envelope.cpp
  src/model_selector.cpp
  src/evaluate_case.cpp
  src/run_scene.cpp
  src/answers_output.cpp
)
add_library(roughsphere::scenes ALIAS roughsphere_scenes)
target_include_directories(roughsphere_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(roughsphere_scenes
  PUBLIC roughsphere::model roughsphere::units roughsphere::datasets toml11::toml11 nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt Threads::Threads roughsphere_warnings)
# Where the shipped materials table and envelope data live (the defaults of `roughsphere scene`).
target_sources(roughsphere_scenes PRIVATE src/shipped_files.cpp)
roughsphere_install_component(scenes TARGETS roughsphere_scenes COMPONENTS model units datasets
  PACKAGES toml11 "nlohmann_json 3.10" fmt Threads)
