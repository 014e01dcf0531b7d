// Refitting speed (issue 5): Eq. 17 on 10,000 points, goal under 1 s for the whole fit (Ceres
// solve, covariance, statistics before and after). Medians over repetitions: the machine is
// shared and noisy, so read the median and compare ratios within one run.
#include <benchmark/benchmark.h>

#include "roughsphere/fitting/fit.hpp"
#include "roughsphere/fitting/synthetic_points.hpp"

using namespace roughsphere;
using namespace roughsphere::fitting;

namespace {

FitTable eq17_points(int n_alpha, int n_tau) {
  CorrelationCoefficients truth;
  truth.eq17[0] = 1.2, truth.eq17[1] = 0.1;
  SyntheticOptions g;
  g.alpha = log_spaced(1e-3, 200.0, n_alpha);
  g.tau = log_spaced(10.0, 1e4, n_tau);
  g.a_L_ratio = g.omega_b_edge_ratio = g.kappa_ratio = false;
  g.rel_noise = 0.02;
  g.seed = 12345;
  return synthetic_points(truth, g);
}

void BM_refit_eq17(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  const FitTable table = eq17_points(side, side);
  FitOptions o;
  o.correlation = CorrelationKind::eq17;  // from the paper's coefficients
  int iterations = 0;
  for (auto _ : state) {
    const FitReport r = fit_correlations(table, o);
    iterations = r.fits.at(0).iterations;
    benchmark::DoNotOptimize(r.coefficients.eq17[0]);
  }
  state.counters["points"] = static_cast<double>(table.points.size());
  state.counters["ceres_iterations"] = iterations;
}
BENCHMARK(BM_refit_eq17)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond)->Repetitions(7)
    ->ReportAggregatesOnly(true);

void BM_refit_eq20_quadrature(benchmark::State& state) {
  FitOptions o;
  o.correlation = CorrelationKind::eq20;
  o.quadrature.points = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const FitReport r = fit_correlations(FitTable{}, o);
    benchmark::DoNotOptimize(r.coefficients.eq20[0]);
  }
}
BENCHMARK(BM_refit_eq20_quadrature)->Arg(100)->Unit(benchmark::kMillisecond)->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
