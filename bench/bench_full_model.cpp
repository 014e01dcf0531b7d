// The full numerical model's speed: one solve at the default tolerance (the mid-range
// case: rho 25 mm, E' 112 GPa, F 50 N, sigma 1 um, c1 6.27 GPa, c2 -0.23; goal < 200 us) and a
// 10,000-case sweep on every core (goal < 3 s on 2 cores).
#include <benchmark/benchmark.h>

#include <cmath>

#include "roughsphere/model/full_model.hpp"
#include "roughsphere/model/influence_operator.hpp"
#include "roughsphere/model/reference_case.hpp"
#include "roughsphere/model/sweep.hpp"

using namespace roughsphere;

namespace {


void BM_FullPlasticMidCase(benchmark::State& state) {
  const ContactParameters c = reference_contact();
  const MicrohardnessParameters h = reference_hardness;
  solve_plastic(c, h);  // builds and caches the grid's operator: not part of a solve
  int iterations = 0, nodes = 0;
  for (auto _ : state) {
    const FullModelResult r = solve_plastic(c, h);
    benchmark::DoNotOptimize(r.P0_ratio);
    iterations = r.diagnostics.iterations;
    nodes = r.diagnostics.nodes;
    if (!r.report.usable()) state.SkipWithError("not converged");
  }
  state.counters["newton_iterations"] = iterations;
  state.counters["nodes"] = nodes;
}
BENCHMARK(BM_FullPlasticMidCase)->Unit(benchmark::kMicrosecond);

void BM_GreenwoodTrippMidCase(benchmark::State& state) {
  const ContactParameters c = reference_contact();
  const GreenwoodTrippParameters mu{static_cast<double>(state.range(0))};
  solve_greenwood_tripp(c, mu);
  for (auto _ : state) {
    const FullModelResult r = solve_greenwood_tripp(c, mu);
    benchmark::DoNotOptimize(r.P0_ratio);
    if (!r.report.usable()) state.SkipWithError("not converged");
  }
}
BENCHMARK(BM_GreenwoodTrippMidCase)->Arg(4)->Arg(17)->Unit(benchmark::kMicrosecond);

// What the first full or GT solve in a process pays on top of a warm one: building the
// influence operator of its grid (the mid case's 53 nodes; the grid's shape depends on alpha).
void BM_BuildInfluenceOperator(benchmark::State& state) {
  RadialGridSpec spec;
  spec.intervals = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const InfluenceOperator op = build_influence_operator(spec);
    benchmark::DoNotOptimize(op.G.data());
  }
}
BENCHMARK(BM_BuildInfluenceOperator)->Arg(52)->Unit(benchmark::kMillisecond);

// 25 alpha x 10 tau x 5 c2 x 8 c1/E' = 10,000 cases, all physical in the 25 mm frame.
std::vector<SweepCase> ten_thousand_cases() {
  SweepGrid g;
  for (int i = 0; i < 25; ++i) g.alpha.push_back(1e-2 * std::pow(3000.0, i / 24.0));    // 0.01..30
  for (int i = 0; i < 10; ++i) g.tau.push_back(50.0 * std::pow(400.0, i / 9.0));        // 50..2e4
  g.c2 = {-0.35, -0.25, -0.15, -0.05, 0.0};
  for (int i = 0; i < 8; ++i) g.c1_over_Eprime.push_back(0.01 * std::pow(10.0, i / 7.0));  // 0.01..0.1
  return sweep_cases(g);
}

void BM_Sweep10000(benchmark::State& state) {
  const std::vector<SweepCase> cases = ten_thousand_cases();
  SweepOptions o;
  o.threads = static_cast<int>(state.range(0));
  run_sweep(cases, o);  // warm the operator cache (a handful of grid shapes)
  std::size_t converged = 0, outside = 0;
  for (auto _ : state) {
    const auto records = run_sweep(cases, o);
    converged = outside = 0;
    for (const auto& r : records) {
      converged += r.result.report.status == Status::converged;
      outside += r.result.report.status == Status::outside_validity;
    }
  }
  state.counters["cases"] = static_cast<double>(cases.size());
  state.counters["converged"] = static_cast<double>(converged);
  state.counters["outside_validity"] = static_cast<double>(outside);
}
BENCHMARK(BM_Sweep10000)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
