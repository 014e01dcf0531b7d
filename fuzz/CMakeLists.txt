# libFuzzer harnesses (clang only): configure with
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DROUGHSPHERE_FUZZ=ON
# and run them all for a bounded time with scripts/fuzz.sh build-fuzz 60, or one by hand, e.g.
#   build-fuzz/bin/fuzz_units -max_total_time=60 fuzz/corpus/units
# The same sources are replayed over fuzz/corpus and fuzz/regressions by the normal test suite
# (tests/fuzz/CMakeLists.txt); roughsphere_fuzz_harnesses.cmake lists them once for both.
include(${CMAKE_CURRENT_LIST_DIR}/roughsphere_fuzz_harnesses.cmake)

function(roughsphere_add_fuzzer name)
  add_executable(${name} ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

foreach(harness IN LISTS ROUGHSPHERE_FUZZ_HARNESSES)
  roughsphere_add_fuzzer(fuzz_${harness} ${CMAKE_CURRENT_LIST_DIR}/fuzz_${harness}.cpp)
  target_link_libraries(fuzz_${harness} PRIVATE ${ROUGHSPHERE_FUZZ_LIBS_${harness}} roughsphere_warnings)
endforeach()
