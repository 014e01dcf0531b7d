# libFuzzer harnesses (clang only): configure with
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DROUGHSPHERE_FUZZ=ON
# and run e.g. build-fuzz/bin/fuzz_units -max_total_time=60 fuzz/corpus/units
function(roughsphere_add_fuzzer name)
  add_executable(${name} ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

roughsphere_add_fuzzer(fuzz_units fuzz_units.cpp)
target_link_libraries(fuzz_units PRIVATE roughsphere::units)
