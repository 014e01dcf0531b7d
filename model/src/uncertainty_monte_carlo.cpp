// Monte Carlo propagation (GUM Supplement 1, JCGM 101:2008): draws of the inputs, the model on
// each draw, sample statistics and the probabilistically symmetric 95 % coverage interval.
#include <algorithm>
#include <cmath>

#include "roughsphere/model/invalid_input.hpp"
#include "uncertain_inputs.hpp"

namespace roughsphere::uncertainty {

namespace {

// The allowed range of a signed input (normal, truncated by redrawing): Poisson's ratios in
// (-1, 0.5), the microhardness exponent c2 in (-1, 0] (cmy_plastic_law.hpp).
bool in_range(const std::string& name, double v) {
  if (name == "c2") return v > -1.0 && v <= 0.0;
  return v > -1.0 && v < 0.5;  // nu1, nu2
}

// Quantile of sorted values at probability q by linear interpolation between order statistics
// (Hyndman & Fan 1996, definition 7): with M = 10^4 the 2.5 % point lies between the 250th and
// 251st values; JCGM 101 sec. 7.7.2 takes the order statistic itself, a difference far below the
// sampling error of the quantile.
double quantile(const std::vector<double>& sorted, double q) {
  const double h = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

MonteCarloResult propagate_monte_carlo(const Problem& p, const MonteCarloOptions& options) {
  require_in_range("samples", options.samples, "", 100, 10000000);
  if (!options.standard_normal) throw InvalidInput("samples", "no random source given");
  MonteCarloResult r;
  r.first_order = propagate_linear(p);  // also validates the inputs
  r.samples = options.samples;
  const std::size_t n = p.inputs.size();
  // Log-normal with mean x and standard deviation u: ln X ~ N(mu_l, s^2) with
  // s^2 = ln(1 + (u/x)^2) and mu_l = ln x - s^2/2 (the moments of the log-normal distribution).
  std::vector<double> s(n, 0.0), mu_l(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const Input& in = p.inputs[i];
    const bool positive = positive_input(in.name);
    r.distributions.push_back(in.u == 0.0 ? "fixed" : positive ? "log-normal" : "normal (truncated)");
    if (positive && in.u > 0.0) {
      if (!(in.value > 0.0))
        throw InvalidInput(in.name, in.name + " = " + format_number(in.value) + " " +
                                        input_unit(in.name) + " must be > 0 to carry an uncertainty");
      s[i] = std::sqrt(std::log1p((in.u / in.value) * (in.u / in.value)));
      mu_l[i] = std::log(in.value) - 0.5 * s[i] * s[i];
    }
  }
  std::vector<std::vector<double>> values(static_cast<std::size_t>(n_outputs));
  for (auto& v : values) v.reserve(static_cast<std::size_t>(options.samples));
  std::vector<double> x(n);
  for (int draw = 0; draw < options.samples; ++draw) {
    for (std::size_t i = 0; i < n; ++i) {
      const Input& in = p.inputs[i];
      if (in.u == 0.0) {
        x[i] = in.value;
      } else if (positive_input(in.name)) {
        x[i] = std::exp(mu_l[i] + s[i] * options.standard_normal());
      } else {
        for (int tries = 0;; ++tries) {
          x[i] = in.value + in.u * options.standard_normal();
          if (in_range(in.name, x[i])) break;
          ++r.truncated;
          if (tries > 1000)
            throw InvalidInput(in.name, "the uncertainty of " + in.name +
                                            " leaves almost no draw inside its allowed range");
        }
      }
    }
    bool usable = false;
    Evaluation e;
    try {
      e = evaluate(p, x);
      usable = e.report.usable();
    } catch (const InvalidInput&) {
      usable = false;  // a draw outside what the model accepts (e.g. sigma > 1 mm): left out
    }
    if (!usable) {
      ++r.failed;
      continue;
    }
    for (std::size_t k = 0; k < static_cast<std::size_t>(n_outputs); ++k) values[k].push_back(e.y[k]);
  }
  const std::size_t m = values[0].size();
  if (m < 2)
    throw InvalidInput("inputs", "fewer than 2 of " + std::to_string(options.samples) +
                                     " draws gave a usable solve: the input uncertainties take the draws "
                                     "outside what the model accepts; give smaller ones");
  for (std::size_t k = 0; k < static_cast<std::size_t>(n_outputs); ++k) {
    std::vector<double>& v = values[k];
    double mean = 0.0;
    for (double y : v) mean += y;
    mean /= static_cast<double>(m);
    double ss = 0.0;
    for (double y : v) ss += (y - mean) * (y - mean);
    r.mean[k] = mean;
    r.u[k] = std::sqrt(ss / static_cast<double>(m - 1));  // JCGM 101 Eq. 13
    std::sort(v.begin(), v.end());
    r.low_95[k] = quantile(v, 0.025);
    r.high_95[k] = quantile(v, 0.975);
  }
  return r;
}

}  // namespace roughsphere::uncertainty
