# The Python module `roughsphere` (pybind11; Debian's pybind11-dev and python3-numpy). Built into
# build/python/ (importable with PYTHONPATH=build/python) and installed into
# ROUGHSPHERE_PYTHON_INSTALL_DIR under the prefix. See python/README.md.
#
# The interpreter: Debian's /usr/bin/python3 when it exists, the one the Debian packages
# (numpy, pybind11, pytest, matplotlib) are installed for; another one (a pyenv or venv first on
# PATH) usually lacks them. Override with -DPython3_EXECUTABLE=...
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 REQUIRED CONFIG)

# The libraries the module links are static: they must be position-independent to go into a
# shared object.
set_target_properties(roughsphere_parameter_ranges roughsphere_model roughsphere_units roughsphere_datasets roughsphere_fitting
  roughsphere_reports PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The CLI's JSON writers the module returns as Python objects, compiled into it (the CLI's own
# files, not copies): `solve --json`'s "u_num" and "uncertainty" objects, and `datasets show
# --json`'s set (which computes each point's alpha and tau through the CLI's contact_of).
set(_rs_cli ${PROJECT_SOURCE_DIR}/cli)
add_library(roughsphere_python_cli_json OBJECT
  ${_rs_cli}/uncertainty_output.cpp ${_rs_cli}/datasets_summary.cpp ${_rs_cli}/datasets_truth.cpp)
set_target_properties(roughsphere_python_cli_json PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(roughsphere_python_cli_json PUBLIC ${_rs_cli})
target_link_libraries(roughsphere_python_cli_json PUBLIC roughsphere::model roughsphere::datasets roughsphere::reports
  nlohmann_json::nlohmann_json fmt::fmt PRIVATE roughsphere_warnings)

# NO_EXTRAS: no link-time optimisation (it doubled the link time; the libraries are not LTO-built).
pybind11_add_module(roughsphere_python MODULE NO_EXTRAS src/module.cpp src/contact_models.cpp src/data_and_fit.cpp
  src/uncertainty_bindings.cpp)
set_target_properties(roughsphere_python PROPERTIES
  OUTPUT_NAME roughsphere
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(roughsphere_python PRIVATE roughsphere::model roughsphere::datasets roughsphere::fitting
  roughsphere_python_cli_json roughsphere_warnings)

set(ROUGHSPHERE_PYTHON_INSTALL_DIR
  "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
  CACHE STRING "where `cmake --install` puts the Python module, relative to the prefix")
install(TARGETS roughsphere_python LIBRARY DESTINATION ${ROUGHSPHERE_PYTHON_INSTALL_DIR})
# For the tests (tests/python, tests/package): the interpreter the module was built for.
set(ROUGHSPHERE_PYTHON_EXECUTABLE "${Python3_EXECUTABLE}" CACHE INTERNAL "")
