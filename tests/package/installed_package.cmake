# The installed package, used as a user would (issue 17). Run by CTest as
#   cmake -DMODE=<full|model_only> -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -P installed_package.cmake
# full:       installs the build tree into a temporary prefix, MOVES the prefix, runs the moved
#             `roughsphere report` and `scene run` on the shipped examples (so the data must be
#             found from the executable, not from the source tree), then builds the consumer
#             project (examples/consumer) against the moved package and checks its output
#             against the installed CLI's JSON; with PYTHON, imports the installed Python module
#             from the moved site-packages and checks it too.
# model_only: configures the source with ROUGHSPHERE_MODEL_ONLY=ON and every other dependency
#             disabled (a find_package of one fails), builds, installs, and builds the consumer's
#             model-only part against that installation.
cmake_minimum_required(VERSION 3.20)

function(run)
  cmake_parse_arguments(R "" "OUTPUT;ERROR_MESSAGE" "COMMAND" ${ARGN})
  execute_process(COMMAND ${R_COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " shown "${R_COMMAND}")
    message(FATAL_ERROR "${R_ERROR_MESSAGE}\n  command: ${shown}\n  exit: ${rc}\n  stdout: ${out}\n  stderr: ${err}")
  endif()
  if(R_OUTPUT)
    set(${R_OUTPUT} "${out}" PARENT_SCOPE)
  endif()
endfunction()

# The same compiler cache settings as scripts/build.sh, so the builds below reuse its objects.
set(cache_args -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER} -DCMAKE_BUILD_TYPE=Release)
set(model_only_args -DCMAKE_POSITION_INDEPENDENT_CODE=${PIC})  # as the main build compiles the model
set(ENV{CCACHE_BASEDIR} "${SOURCE_DIR}")
set(ENV{CCACHE_NOHASHDIR} "1")
unset(ENV{ROUGHSPHERE_DATA_DIR})

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(prefix "${WORK_DIR}/moved-prefix")

if(MODE STREQUAL "model_only")
  set(disabled "")
  foreach(p HDF5 Ceres toml11 fmt nlohmann_json CLI11 Catch2 benchmark)
    list(APPEND disabled -DCMAKE_DISABLE_FIND_PACKAGE_${p}=ON)
  endforeach()
  run(COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK_DIR}/model-build" ${cache_args}
              -DROUGHSPHERE_MODEL_ONLY=ON ${disabled} ${model_only_args}
      ERROR_MESSAGE "ROUGHSPHERE_MODEL_ONLY=ON does not configure with Eigen alone")
  run(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/model-build" -j 2
      ERROR_MESSAGE "the model-only build failed")
  run(COMMAND ${CMAKE_COMMAND} --install "${WORK_DIR}/model-build" --prefix "${prefix}"
      ERROR_MESSAGE "installing the model-only build failed")
  if(EXISTS "${prefix}/lib/libroughsphere_datasets.a" OR EXISTS "${prefix}/bin/roughsphere")
    message(FATAL_ERROR "the model-only installation holds more than the model library")
  endif()
  set(consumer_args -DCONSUMER_WITH_DATASETS=OFF)
  set(cli "${BUILD_DIR}/bin/roughsphere")
else()
  run(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix"
      ERROR_MESSAGE "cmake --install failed")
  file(RENAME "${WORK_DIR}/prefix" "${prefix}")
  # Relocatable: the exported package names no absolute path of the build machine (it once
  # exported HDF5's libraries and include folder by path), only paths under ${_IMPORT_PREFIX}
  # computed from where the files are; HDF5 is found again by the consumer (find_dependency).
  file(GLOB_RECURSE package_files "${prefix}/*/cmake/roughsphere/*.cmake")
  if(NOT package_files)
    message(FATAL_ERROR "no roughsphere package files installed under ${prefix}")
  endif()
  foreach(f IN LISTS package_files)
    file(STRINGS "${f}" absolute REGEX "[\";]/[A-Za-z]")
    if(absolute)
      message(FATAL_ERROR "${f} names an absolute path of the build machine:\n${absolute}")
    endif()
  endforeach()
  set(cli "${prefix}/bin/roughsphere")
  set(share "${prefix}/share/roughsphere")
  foreach(f full-model-sweep.h5 gates.toml synthetic-full.h5 envelope.json materials.toml)
    if(NOT EXISTS "${share}/${f}")
      message(FATAL_ERROR "${f} is not installed in share/roughsphere")
    endif()
  endforeach()

  # The moved executable finds its shipped data: the report reads the installed sets.
  run(COMMAND "${cli}" report --no-speed --out "${WORK_DIR}/report"
      ERROR_MESSAGE "the moved installation's `roughsphere report` failed")
  file(READ "${WORK_DIR}/report/summary.json" summary)
  string(FIND "${summary}" "${share}/synthetic-full.h5" installed_set)
  string(FIND "${summary}" "${SOURCE_DIR}/datasets/data" source_path)
  if(installed_set EQUAL -1 OR NOT source_path EQUAL -1)
    message(FATAL_ERROR "the moved report did not read the installed data sets:\n${summary}")
  endif()
  file(GLOB scenes "${share}/examples/scenes/*.toml")
  list(LENGTH scenes scene_count)
  if(scene_count EQUAL 0)
    message(FATAL_ERROR "no example scenes installed in ${share}/examples/scenes")
  endif()
  foreach(scene IN LISTS scenes)
    run(COMMAND "${cli}" scene run "${scene}" OUTPUT answers
        ERROR_MESSAGE "the moved installation's `roughsphere scene run` failed on ${scene}")
    string(JSON envelope GET "${answers}" envelope)
    string(JSON cases LENGTH "${answers}" results)
    if(NOT envelope STREQUAL "${share}/envelope.json" OR cases EQUAL 0)
      message(FATAL_ERROR "scene run ${scene} did not use the installed envelope or answered nothing:\n${answers}")
    endif()
  endforeach()
endif()

# The consumer project against the (moved) installation.
run(COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples/consumer" -B "${WORK_DIR}/consumer-build"
            ${cache_args} "-DCMAKE_PREFIX_PATH=${prefix}" ${consumer_args}
    ERROR_MESSAGE "the consumer project does not configure against the installed package")
run(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/consumer-build" -j 2
    ERROR_MESSAGE "the consumer project does not build against the installed package")

# Its contact radius is the CLI's, the same double (shortest round-trip text on both sides).
run(COMMAND "${WORK_DIR}/consumer-build/contact_radius" OUTPUT consumer_out
    ERROR_MESSAGE "the consumer's contact_radius failed")
run(COMMAND "${cli}" solve --model compact --rho 25mm --Eprime 112GPa --sigma 1um --m 0.1 --F 100N --json
    OUTPUT solve_json ERROR_MESSAGE "roughsphere solve failed")
string(JSON expected GET "${solve_json}" a_L_ratio)
if(NOT consumer_out STREQUAL "a_L_ratio ${expected}\n")
  message(FATAL_ERROR "consumer printed '${consumer_out}', the CLI's a_L_ratio is ${expected}")
endif()
message(STATUS "consumer: ${consumer_out}")

if(NOT MODE STREQUAL "model_only")
  # The data-set reader of the package reads the installed file as the CLI does.
  run(COMMAND "${WORK_DIR}/consumer-build/count_sets" "${share}/synthetic-full.h5" OUTPUT counted
      ERROR_MESSAGE "the consumer's count_sets failed")
  run(COMMAND "${cli}" datasets list --json "${share}/synthetic-full.h5" OUTPUT listing
      ERROR_MESSAGE "roughsphere datasets list failed")
  string(JSON sets LENGTH "${listing}" files 0 sets)
  set(points 0)
  math(EXPR last "${sets} - 1")
  foreach(i RANGE ${last})
    string(JSON n GET "${listing}" files 0 sets ${i} point_count)
    math(EXPR points "${points} + ${n}")
  endforeach()
  if(NOT counted STREQUAL "sets ${sets} points ${points}\n")
    message(FATAL_ERROR "count_sets printed '${counted}', the CLI lists ${sets} sets of ${points} points")
  endif()
  message(STATUS "consumer: ${counted}")

  # The Python module, imported from the moved installation's site-packages.
  if(PYTHON AND PYTHON_DIR)
    set(ENV{PYTHONPATH} "${prefix}/${PYTHON_DIR}")
    run(COMMAND "${PYTHON}" -c
        "import sys\nimport roughsphere as rs\nassert rs.__file__.startswith(sys.argv[1]), rs.__file__\nprint('a_L_ratio', repr(rs.compact(25e-3, 112e9, 1e-6, 0.1, 100.0).a_L_ratio))"
        "${prefix}/" OUTPUT python_out
        ERROR_MESSAGE "the installed Python module does not import from the moved prefix")
    if(NOT python_out STREQUAL "a_L_ratio ${expected}\n")
      message(FATAL_ERROR "the installed Python module printed '${python_out}', the CLI's a_L_ratio is ${expected}")
    endif()
    message(STATUS "python: ${python_out}")
  endif()
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
