# The fuzz harnesses (fuzz/fuzz_<name>.cpp) replayed without libFuzzer, with any compiler: each is
# linked with fuzz/replay_main.cpp into replay_<name> and run by CTest over its seed corpus
# (fuzz/corpus/<name>) and its regression inputs (fuzz/regressions/<name>, inputs that once
# crashed; see the README there). A harness aborts when a property fails, so the test fails.
include(${PROJECT_SOURCE_DIR}/fuzz/roughsphere_fuzz_harnesses.cmake)

foreach(harness IN LISTS ROUGHSPHERE_FUZZ_HARNESSES)
  add_executable(replay_${harness}
    ${PROJECT_SOURCE_DIR}/fuzz/fuzz_${harness}.cpp ${PROJECT_SOURCE_DIR}/fuzz/replay_main.cpp)
  target_link_libraries(replay_${harness} PRIVATE ${ROUGHSPHERE_FUZZ_LIBS_${harness}} roughsphere_warnings)
  add_test(NAME fuzz_replay_${harness}
           COMMAND replay_${harness} ${PROJECT_SOURCE_DIR}/fuzz/corpus/${harness}
                   ${PROJECT_SOURCE_DIR}/fuzz/regressions/${harness})
  set_tests_properties(fuzz_replay_${harness} PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()

# The bugs found by the fuzzers and while writing the harnesses, checked by their error messages
# (file, line, wording).
roughsphere_add_test(test_fuzz_findings SOURCES test_fuzz_findings.cpp
  LIBS roughsphere::datasets roughsphere::scenes roughsphere::reports roughsphere::units)
