# The data-set library: the HDF5 store with provenance, the sweep table, CSV/TOML import and
# export, and the seeded generator of synthetic sets. Depends on HDF5 and the units library, NOT
# on the model (data flows datasets -> model).
# HDF5 (C and C++ APIs) as one target, for this library and for tests that write files by hand.
add_library(roughsphere_hdf5 INTERFACE)
target_include_directories(roughsphere_hdf5 SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(roughsphere_hdf5 INTERFACE ${HDF5_DEFINITIONS} ${HDF5_CXX_DEFINITIONS})
target_link_libraries(roughsphere_hdf5 INTERFACE ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})

add_library(roughsphere_datasets
  src/data_error.cpp
  src/dataset.cpp
  src/atomic_file.cpp
  src/streamed_file.cpp
  src/write_lock.cpp
  src/temporaries.cpp
  src/hdf5_io.cpp
  src/isolated_read.cpp
  src/hdf5_superblock.cpp
  src/hdf5_writer.cpp
  src/input_file.cpp
  src/store.cpp
  src/sweep_table.cpp
  src/number_format.cpp
  src/csv_import.cpp
  src/csv_export.cpp
  src/file_digest.cpp
  src/metadata.cpp
  src/metadata_uncertainty.cpp
  src/toml_guard.cpp
  src/toml_text.cpp
  src/portable_random.cpp
  src/generator.cpp
  src/synthetic_families.cpp
  src/shipped_data.cpp
)
# The source tree, the last place the shipped data is looked for (shipped_data.hpp); generated so
# that only this object depends on where the tree was cloned.
configure_file(src/source_tree.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/source_tree.cpp @ONLY)
target_sources(roughsphere_datasets PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/source_tree.cpp)
# The portable normal deviates must not change with the compiler's choice to fuse a*b+c.
set_source_files_properties(src/portable_random.cpp src/generator.cpp
  PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
add_library(roughsphere::datasets ALIAS roughsphere_datasets)
target_include_directories(roughsphere_datasets
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(roughsphere_datasets
  PUBLIC roughsphere::units toml11::toml11  # toml_text.hpp returns a toml::value
         roughsphere::parameter_ranges  # the ranges the model also checks, nothing of the model
  PRIVATE $<BUILD_INTERFACE:roughsphere_hdf5> roughsphere_warnings)
# roughsphere_hdf5 names this machine's HDF5 libraries by path (FindHDF5 at configure time), so it
# is used in the build tree only. The installed package links roughsphere::hdf5 instead, which
# its datasets component defines from the consumer's own find_package(HDF5): no absolute path of
# the build machine is exported, and a moved or copied installation links the HDF5 it finds.
target_link_libraries(roughsphere_datasets INTERFACE $<INSTALL_INTERFACE:roughsphere::hdf5>)
# nettle (Debian nettle-dev): SHA-256 of imported source files, for their provenance. Linked by
# its plain name (header and library on the default paths), so an exported package needs no
# imported target for it.
find_library(ROUGHSPHERE_NETTLE_LIBRARY nettle REQUIRED)
target_link_libraries(roughsphere_datasets PRIVATE nettle)
target_compile_features(roughsphere_datasets PUBLIC cxx_std_17)
roughsphere_install_component(datasets TARGETS roughsphere_datasets COMPONENTS units parameter_ranges
  PACKAGES toml11 "HDF5 COMPONENTS CXX"  # CXX alone: the C component needs a consumer with C enabled
  CODE [[
if(NOT TARGET roughsphere::hdf5)  # the HDF5 libraries (C++ and C) just found, for the static library
  add_library(roughsphere::hdf5 INTERFACE IMPORTED)
  set_target_properties(roughsphere::hdf5 PROPERTIES INTERFACE_LINK_LIBRARIES "${HDF5_LIBRARIES}")
endif()
]])
