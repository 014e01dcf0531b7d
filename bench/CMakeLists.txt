# Google Benchmark programs (Debian's libbenchmark-dev). Speed is measured here, never in tests.
find_package(benchmark REQUIRED)

add_executable(bench_compact bench_compact.cpp)
target_link_libraries(bench_compact PRIVATE roughsphere::model benchmark::benchmark roughsphere_warnings)

# --- fitting (issue 5): refit speed ---
find_package(benchmark REQUIRED)
add_executable(bench_fit bench_fit.cpp)
target_link_libraries(bench_fit PRIVATE roughsphere::fitting benchmark::benchmark roughsphere_warnings)
