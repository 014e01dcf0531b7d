// The compact model's full evaluation from raw inputs, and one quadrature of Eq. 19.
// Run: build/bin/bench_compact --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "roughsphere/model/bulk_deformation.hpp"
#include "roughsphere/model/compact.hpp"
#include "roughsphere/model/reference_case.hpp"

namespace {

using namespace roughsphere;

// The mid-range case: rho 25 mm, E' 112 GPa, F 50 N, sigma 1 um (m from Lambert-Fletcher).
void BM_compact_full_evaluation(benchmark::State& state) {
  ContactParameters c = reference_contact();
  for (auto _ : state) {
    benchmark::DoNotOptimize(c);  // the inputs are opaque to the optimiser every iteration
    const CompactResult r = compact_model(c);
    benchmark::DoNotOptimize(r.P0_Pa);
    benchmark::DoNotOptimize(r.a_L_m);
    benchmark::DoNotOptimize(r.gamma);
    benchmark::DoNotOptimize(r.kappa_m);
  }
}
BENCHMARK(BM_compact_full_evaluation);

void BM_eq19_quadrature(benchmark::State& state) {
  double xi = 0.7, gamma = 2.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(xi);
    benchmark::DoNotOptimize(gamma);
    benchmark::DoNotOptimize(bulk_deformation_ratio_eq19(xi, gamma).value);
  }
}
BENCHMARK(BM_eq19_quadrature);

void BM_eq19_quadrature_edge(benchmark::State& state) {
  double xi = 1.0, gamma = 2.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(xi);
    benchmark::DoNotOptimize(bulk_deformation_ratio_eq19(xi, gamma).value);
  }
}
BENCHMARK(BM_eq19_quadrature_edge);

}  // namespace

BENCHMARK_MAIN();
