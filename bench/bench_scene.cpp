// A scene of 10,000 contacts spread over alpha 1e-3..10 (tau 30..8000, c2 in {0, -0.1, -0.23},
// h = c1 (4 sigma/(m 1 um))^c2 / E' in 0.02..0.09; the generator of tests/scenes), answered with
// the automatic model choice (full:0) and with the full model everywhere (full:1), on every core,
// for outputs a_L, P0, kappa (outputs:0) or every scalar with gamma (outputs:1), at tolerance 5 %
// or 10 %. Run with
//   bench/bench_scene --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// and quote the ratio of the medians of a full:0 / full:1 pair. Counters: how many answers each
// model served; on full:1, the largest relative error of the automatic answers (worst over the
// requested outputs) against the full model, and its largest ratio to the bound each reported.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "roughsphere/model/contact.hpp"
#include "roughsphere/scenes/error_envelope.hpp"
#include "roughsphere/scenes/run_scene.hpp"
#include "roughsphere/scenes/shipped_files.hpp"

namespace {

using namespace roughsphere;
using namespace roughsphere::scenes;

constexpr std::size_t contacts = 10000;

double uniform(std::uint64_t& s) {  // Knuth MMIX LCG: the same sequence everywhere
  s = s * 6364136223846793005ULL + 1442695040888963407ULL;
  return double(s >> 11) * (1.0 / 9007199254740992.0);
}

/// outputs 0: a_L, P0, kappa; 1: every scalar (with gamma).
OutputSet outputs_of(int kind) {
  OutputSet o;
  if (kind == 1) return OutputSet::scalars();
  for (Output x : {Output::a_L, Output::P0, Output::kappa}) o.add(x);
  return o;
}

Scene make_scene(double tolerance, const OutputSet& outputs) {
  Scene out;
  out.file = "(bench)";
  std::uint64_t seed = 20261213;
  const double c2s[] = {0.0, -0.1, -0.23};
  for (std::size_t i = 0; i < contacts; ++i) {
    const double alpha = 1e-3 * std::pow(1e4, uniform(seed));
    const double tau = 30.0 * std::pow(8000.0 / 30.0, uniform(seed));
    const double c2 = c2s[std::size_t(uniform(seed) * 3) % 3];
    const double h = 0.02 * std::pow(0.09 / 0.02, uniform(seed));
    SceneContact c;
    c.contact.rho_m = 0.01;
    c.contact.Eprime_Pa = 112e9;
    const double a_H = c.contact.rho_m / tau;
    c.loads_N = {4.0 * c.contact.Eprime_Pa * a_H * a_H * a_H / (3.0 * c.contact.rho_m)};
    c.contact.sigma_m = alpha * c.contact.rho_m / (tau * tau);
    c.contact.slope = lambert_fletcher_slope(c.contact.sigma_m);
    c.hardness = {h * c.contact.Eprime_Pa / std::pow(4.0 * c.contact.sigma_m / (c.contact.slope * 1e-6), c2), c2};
    c.tolerance = tolerance;
    c.outputs = outputs;
    out.contacts.push_back(c);
  }
  return out;
}

const ErrorEnvelope& envelope() {
  static const ErrorEnvelope e = read_envelope(std::string(scenes::shipped_scenes_dir()) + "/envelope.json");
  return e;
}

double answer_error(const CaseAnswer& a, const CaseAnswer& f, const OutputSet& o) {
  double e = 0.0;
  if (o.has(Output::a_L)) e = std::max(e, std::abs(*a.a_L_m / *f.a_L_m - 1));
  if (o.has(Output::P0)) e = std::max(e, std::abs(*a.P0_Pa / *f.P0_Pa - 1));
  if (o.has(Output::gamma)) e = std::max(e, std::abs(*a.gamma / *f.gamma - 1));
  if (o.has(Output::kappa)) e = std::max(e, std::abs(*a.kappa_m / *f.kappa_m - 1));
  return e;
}

/// range(0): 0 automatic choice, 1 full model everywhere; range(1): outputs kind (outputs_of);
/// range(2): tolerance in thousandths.
void BM_Scene(benchmark::State& state) {
  const bool full_everywhere = state.range(0) == 1;
  const OutputSet outputs = outputs_of(int(state.range(1)));
  const double tolerance = double(state.range(2)) / 1000.0;
  const Scene scene = make_scene(tolerance, outputs);
  RunOptions o;
  if (full_everywhere) o.forced = Model::full;
  std::vector<CaseAnswer> answers;
  for (auto _ : state) {
    answers = run_scene(scene, envelope(), o);
    benchmark::DoNotOptimize(answers.data());
  }
  int served[4] = {0, 0, 0, 0};  // by Model: hertz, compact, extended, full
  for (const auto& a : answers) ++served[static_cast<int>(a.selection.model)];
  state.counters["hertz"] = served[static_cast<int>(Model::hertz)];
  state.counters["compact"] = served[static_cast<int>(Model::compact)];
  state.counters["extended"] = served[static_cast<int>(Model::extended)];
  state.counters["full"] = served[static_cast<int>(Model::full)];
  if (!full_everywhere) return;
  // The largest error of the automatic answers against these, outside the timing.
  const std::vector<CaseAnswer> automatic = run_scene(scene, envelope(), {});
  double worst = 0.0, worst_over_bound = 0.0;
  int compared = 0, unusable = 0;
  for (std::size_t i = 0; i < answers.size(); ++i) {
    const CaseAnswer &a = automatic[i], &f = answers[i];
    if (!f.report.usable()) {
      ++unusable;
      continue;
    }
    if (!a.report.usable()) continue;
    ++compared;
    const double e = answer_error(a, f, outputs);
    worst = std::max(worst, e);
    if (a.selection.error_bound && *a.selection.error_bound > 0)
      worst_over_bound = std::max(worst_over_bound, e / *a.selection.error_bound);
  }
  state.counters["auto_largest_error"] = worst;
  state.counters["auto_error_over_bound"] = worst_over_bound;
  state.counters["compared"] = compared;
  state.counters["full_unusable"] = unusable;
}

}  // namespace

BENCHMARK(BM_Scene)
    ->ArgNames({"full", "outputs", "tol_permille"})
    ->Args({0, 0, 50})->Args({1, 0, 50})
    ->Args({0, 0, 100})->Args({1, 0, 100})
    ->Args({0, 1, 50})->Args({1, 1, 50})
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_MAIN();
