# Google Benchmark programs (Debian's libbenchmark-dev). Speed is measured here, never in tests.
find_package(benchmark REQUIRED)

add_executable(bench_compact bench_compact.cpp)
target_link_libraries(bench_compact PRIVATE roughsphere::model benchmark::benchmark roughsphere_warnings)
