// Speed against error of the full model over grid sizes, coarse to fine: per grid size the time
// of one solve and the relative errors of P0', a_L' and kappa' against a grid-converged solution
// (N = 1600 intervals; second-order convergence puts it within ~1e-6), for the plastic model
// (label "full", the mid-range contact at sigma 0.1, 1 and 10 um, i.e. alpha 0.061,
// 0.61, 6.1) and Greenwood-Tripp (label "gt", mu = 4 and 17 at sigma 1 um). The label is the
// reports' SpeedRow::model, the "nodes" counter its nodes. The reports issue can draw it from
//   speed_vs_error --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//                  --benchmark_format=csv
// (the median rows; the error counters are identical across repetitions).
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <utility>

#include "roughsphere/model/full_model.hpp"
#include "roughsphere/model/reference_case.hpp"

using namespace roughsphere;

namespace {

ContactParameters contact(double sigma_m) { return reference_contact(sigma_m); }

const MicrohardnessParameters steel = reference_hardness;

// Plastic (mu = 0) or Greenwood-Tripp (mu > 0) at sigma, on a grid of `intervals` (0: default).
FullModelResult solve(double sigma_m, double mu, int intervals) {
  FullModelOptions o;
  o.intervals = intervals;
  return mu > 0.0 ? solve_greenwood_tripp(contact(sigma_m), {mu}, o)
                  : solve_plastic(contact(sigma_m), steel, o);
}

const FullModelResult& reference(double sigma_m, double mu) {
  static std::map<std::pair<double, double>, FullModelResult> cache;
  const auto key = std::make_pair(sigma_m, mu);
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, solve(sigma_m, mu, 1600)).first;
  return it->second;
}

void run(benchmark::State& state, double sigma, double mu) {
  const int intervals = static_cast<int>(state.range(0));
  const FullModelResult& ref = reference(sigma, mu);
  FullModelResult r = solve(sigma, mu, intervals);  // warm the operator cache
  for (auto _ : state) {
    r = solve(sigma, mu, intervals);
    // The const overload: benchmark 1.7's non-const DoNotOptimize ("+r,m") let GCC put the
    // double through a general register and the value read afterwards was garbage.
    const double& p0 = r.P0_ratio;
    benchmark::DoNotOptimize(p0);
  }
  if (!r.report.usable() || !ref.report.usable()) state.SkipWithError("not converged");
  state.SetLabel(mu > 0.0 ? "gt" : "full");
  state.counters["alpha"] = r.groups.alpha;
  state.counters["mu"] = mu;
  state.counters["nodes"] = r.diagnostics.nodes;
  state.counters["err_P0_ratio"] = std::abs(r.P0_ratio / ref.P0_ratio - 1);
  state.counters["err_a_L_ratio"] = std::abs(r.a_L_ratio / ref.a_L_ratio - 1);
  state.counters["err_kappa_ratio"] = std::abs(r.kappa_ratio / ref.kappa_ratio - 1);
}

void BM_FullSpeedVsError(benchmark::State& state) {
  run(state, static_cast<double>(state.range(1)) * 1e-7, 0.0);  // range(1): sigma in 0.1 um
}
BENCHMARK(BM_FullSpeedVsError)
    ->ArgsProduct({{12, 16, 24, 32, 42, 64, 96, 128, 192, 256, 384}, {1, 10, 100}})
    ->Unit(benchmark::kMicrosecond);

void BM_GreenwoodTrippSpeedVsError(benchmark::State& state) {
  run(state, 1e-6, static_cast<double>(state.range(1)));  // range(1): mu
}
BENCHMARK(BM_GreenwoodTrippSpeedVsError)
    ->ArgsProduct({{12, 16, 24, 32, 42, 64, 96, 128, 192, 256, 384}, {4, 17}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
