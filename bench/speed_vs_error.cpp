// Speed against error of the full model over grid sizes, coarse to fine: per grid size the time
// of one solve and the relative errors of P0', a_L' and kappa' against a grid-converged solution
// (N = 1600 intervals; second-order convergence puts it within ~1e-6). The reports issue can
// draw it from
//   speed_vs_error --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//                  --benchmark_format=csv
// (the median rows; the error counters are identical across repetitions).
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

#include "roughsphere/model/full_model.hpp"

using namespace roughsphere;

namespace {


ContactParameters contact(double sigma_m) {
  ContactParameters c;
  c.rho_m = 0.025;
  c.Eprime_Pa = 112e9;
  c.load_N = 50;
  c.sigma_m = sigma_m;
  c.slope = lambert_fletcher_slope(sigma_m);
  return c;
}

const MicrohardnessParameters steel{6.27e9, -0.23};

const FullModelResult& reference(double sigma_m) {
  static std::map<double, FullModelResult> cache;
  auto it = cache.find(sigma_m);
  if (it == cache.end()) {
    FullModelOptions o;
    o.intervals = 1600;
    it = cache.emplace(sigma_m, solve_plastic(contact(sigma_m), steel, o)).first;
  }
  return it->second;
}

void BM_SpeedVsError(benchmark::State& state) {
  const double sigma = static_cast<double>(state.range(1)) * 1e-7;  // second argument: sigma in units of 0.1 um
  const ContactParameters c = contact(sigma);
  FullModelOptions o;
  o.intervals = static_cast<int>(state.range(0));
  const FullModelResult& ref = reference(sigma);
  FullModelResult r = solve_plastic(c, steel, o);  // warm the operator cache
  for (auto _ : state) {
    r = solve_plastic(c, steel, o);
    // The const overload: benchmark 1.7's non-const DoNotOptimize ("+r,m") let GCC put the
    // double through a general register and the value read afterwards was garbage.
    const double& p0 = r.P0_ratio;
    benchmark::DoNotOptimize(p0);
  }
  if (!r.report.usable() || !ref.report.usable()) state.SkipWithError("not converged");
  state.counters["alpha"] = r.groups.alpha;
  state.counters["nodes"] = r.diagnostics.nodes;
  state.counters["err_P0_ratio"] = std::abs(r.P0_ratio / ref.P0_ratio - 1);
  state.counters["err_a_L_ratio"] = std::abs(r.a_L_ratio / ref.a_L_ratio - 1);
  state.counters["err_kappa_ratio"] = std::abs(r.kappa_ratio / ref.kappa_ratio - 1);
}
BENCHMARK(BM_SpeedVsError)
    ->ArgsProduct({{12, 16, 24, 32, 42, 64, 96, 128, 192, 256, 384}, {1, 10, 100}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
