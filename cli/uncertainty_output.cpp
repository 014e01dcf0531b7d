#include "uncertainty_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "roughsphere/datasets/portable_random.hpp"

namespace roughsphere::cli {

using namespace roughsphere::uncertainty;

PropagationOutcome propagate(const Problem& problem, const std::string& method, int samples,
                             std::uint64_t seed) {
  PropagationOutcome o;
  o.method = method;
  o.problem = problem;
  o.seed = seed;
  if (method == "monte-carlo") {
    // The project's portable generator: the same draws for a seed on every platform.
    auto normal = std::make_shared<datasets::PortableNormal>(seed);
    o.monte_carlo = propagate_monte_carlo(problem, {samples, [normal] { return (*normal)(); }});
    o.linear = o.monte_carlo->first_order;
  } else {
    o.linear = propagate_linear(problem);
  }
  return o;
}

namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

const OutputValues& standard_uncertainties(const PropagationOutcome& o) {
  return o.monte_carlo ? o.monte_carlo->u : o.linear.u;
}

}  // namespace

nlohmann::json to_json(const PropagationOutcome& o) {
  nlohmann::json j;
  j["method"] = o.method;
  j["derivatives"] = o.linear.derivatives;
  const OutputValues& u = standard_uncertainties(o);
  for (int k = 0; k < n_outputs; ++k) j[output_name(k)] = number(u[static_cast<std::size_t>(k)]);
  nlohmann::json inputs = nlohmann::json::object(), shares = nlohmann::json::object();
  for (std::size_t i = 0; i < o.problem.inputs.size(); ++i) {
    const Input& in = o.problem.inputs[i];
    nlohmann::json entry{{"value", in.value}, {"u", in.u}, {"unit", input_unit(in.name)}};
    if (o.monte_carlo) entry["distribution"] = o.monte_carlo->distributions[i];
    inputs[in.name] = entry;
    if (in.u == 0.0) continue;
    nlohmann::json c = nlohmann::json::object();
    for (int k = 0; k < n_outputs; ++k) c[output_name(k)] = number(o.linear.contribution[i][static_cast<std::size_t>(k)]);
    shares[in.name] = c;
  }
  j["inputs"] = inputs;
  j["contributions"] = shares;
  if (o.monte_carlo) {
    const MonteCarloResult& mc = *o.monte_carlo;
    j["contributions_method"] = "first order (sensitivities at the nominal inputs)";
    j["samples"] = mc.samples;
    j["seed"] = o.seed;
    j["failed"] = mc.failed;
    j["truncated"] = mc.truncated;
    nlohmann::json mean, coverage;
    for (int k = 0; k < n_outputs; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      mean[output_name(k)] = number(mc.mean[kk]);
      coverage[output_name(k)] = {number(mc.low_95[kk]), number(mc.high_95[kk])};
    }
    j["mean"] = mean;
    j["coverage_95"] = coverage;
  }
  return j;
}

std::string to_table(const PropagationOutcome& o) {
  const OutputValues& u = standard_uncertainties(o);
  std::string out;
  if (o.monte_carlo)
    out += fmt::format("uncertainty (Monte Carlo, GUM-S1: {} draws, seed {}, {} not usable; shares "
                       "first order):\n",
                       o.monte_carlo->samples, o.seed, o.monte_carlo->failed);
  else
    out += fmt::format("uncertainty (linear, GUM first order; derivatives {}):\n", o.linear.derivatives);
  static const char* units[n_outputs] = {"Pa", "", "m", "", "m", ""};
  for (int k = 0; k < n_outputs; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const double y = o.linear.nominal.y[kk];
    std::string line = fmt::format("  {:<16} {:>12.4g} {:<2} {:>7.3g} %",
                                   std::string("u(") + output_name(k) + ")", u[kk], units[k],
                                   100.0 * u[kk] / std::abs(y));
    if (o.monte_carlo)
      line += fmt::format("  95 % [{:.5g}, {:.5g}]{}", o.monte_carlo->low_95[kk], o.monte_carlo->high_95[kk],
                          *units[k] ? std::string(" ") + units[k] : std::string());
    // The dominant input: what to measure better.
    double best = -1.0;
    std::string name;
    for (std::size_t i = 0; i < o.problem.inputs.size(); ++i)
      if (o.linear.contribution[i][kk] > best) {
        best = o.linear.contribution[i][kk];
        name = o.problem.inputs[i].name;
      }
    if (best > 0.0) line += fmt::format("  mostly {} ({:.0f} %)", name, 100.0 * best);
    out += line + "\n";
  }
  return out;
}

nlohmann::json to_json(const FullModelGridConvergence& g) {
  nlohmann::json j;
  for (int k = 0; k < n_outputs; ++k)
    j[output_name(k)] = g.available ? number(g.u_num[static_cast<std::size_t>(k)]) : nlohmann::json(nullptr);
  j["grids"] = {g.intervals[0], g.intervals[1], g.intervals[2]};
  if (!g.available) {
    j["gci_method"] = nullptr;
    j["message"] = g.message;
    return j;
  }
  const bool all_confirmed =
      std::all_of(g.ratio.begin(), g.ratio.end(), [](const GciEstimate& e) { return e.order_confirmed; });
  j["gci_method"] = all_confirmed
                        ? "Roache's GCI, three grids confirm order 2: Fs 1.25"
                        : "Roache's GCI, Fs 1.25 where three grids confirm order 2, else Fs 3 (see gci)";
  j["to_standard"] = "u_num = GCI / 1.15 (ASME V&V 20)";
  const char* names[3] = {"P0_ratio", "a_L_ratio", "kappa_ratio"};
  for (std::size_t k = 0; k < 3; ++k) {
    const GciEstimate& e = g.ratio[k];
    j["gci"][names[k]] = {{"method", describe(e)},
                          {"safety_factor", e.safety_factor},
                          {"observed_order", number(e.observed_order)},
                          {"order_used", e.order_used},
                          {"gci_relative", e.gci_relative},
                          {"extrapolated", e.extrapolated}};
  }
  return j;
}

std::string to_table(const FullModelGridConvergence& g) {
  if (!g.available) return "u_num: not available (" + g.message + ")\n";
  std::string out = fmt::format("u_num (grid convergence, GCI / 1.15; grids {} {} {} intervals):\n",
                                g.intervals[0], g.intervals[1], g.intervals[2]);
  const char* names[3] = {"P0'", "a_L'", "kappa'"};
  for (std::size_t k = 0; k < 3; ++k)
    out += fmt::format("  {:<7} {:>9.3g} % relative   {}\n", names[k],
                       100.0 * g.ratio[k].gci_relative / FullModelGridConvergence::expansion_factor,
                       describe(g.ratio[k]));
  return out;
}

}  // namespace roughsphere::cli
