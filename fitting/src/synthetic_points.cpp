#include "roughsphere/fitting/synthetic_points.hpp"

#include <cmath>
#include <sstream>

#include "roughsphere/model/constants.hpp"
#include "roughsphere/model/invalid_input.hpp"

namespace roughsphere::fitting {

double PortableNormal::uniform_open_closed() {
  // (k + 1) / 2^53 with k the top 53 bits: uniform on (0, 1], never 0 (log(0) below).
  return (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53;
}

double PortableNormal::operator()() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double u1 = uniform_open_closed(), u2 = uniform_open_closed();
  const double radius = std::sqrt(-2.0 * std::log(u1));
  spare_ = radius * std::sin(2.0 * pi * u2);
  has_spare_ = true;
  return radius * std::cos(2.0 * pi * u2);
}

std::vector<double> log_spaced(double lo, double hi, int n) {
  require_positive("lo", lo, "");
  require_positive("hi", hi, "");
  std::vector<double> v;
  for (int i = 0; i < n; ++i)
    v.push_back(n == 1 ? lo : lo * std::pow(hi / lo, static_cast<double>(i) / (n - 1)));
  return v;
}

FitTable synthetic_points(const CorrelationCoefficients& c, const SyntheticOptions& o) {
  if (o.alpha.empty() || o.tau.empty())
    throw InvalidInput("alpha", "the synthetic grid is empty: give at least one alpha and one tau");
  require_in_range("rel_noise", o.rel_noise, "(dimensionless)", 0.0, 0.5);
  PortableNormal normal(o.seed);
  auto noisy = [&](double y) { return o.rel_noise > 0.0 ? y * (1.0 + o.rel_noise * normal()) : y; };
  FitTable out;
  std::ostringstream source;
  source << "synthetic: " << o.alpha.size() << " alpha x " << o.tau.size()
         << " tau, rel_noise " << o.rel_noise << ", seed " << o.seed;
  out.source = source.str();
  for (double alpha : o.alpha) {
    for (double tau : o.tau) {
      FitPoint p;
      p.alpha = alpha;
      p.tau = tau;
      const double p0 = correlation::p0_ratio_eq17(alpha, tau, c.eq17);
      const double a_L = o.a_L_from_alt
                             ? correlation::a_L_ratio_alt(alpha, tau, c.alt)
                             : correlation::a_L_ratio_eq18(p0, c.eq18, c.eq18_branch_point);
      const double D = correlation::edge_denominator_eq20(p0, c.eq20);
      const double kappa = correlation::kappa_ratio_eq24(p0, a_L, D);
      // Draw in a fixed order so that a seed's deviates do not depend on which columns are kept.
      const double y_p0 = o.noise_on_P0 ? noisy(p0) : p0;
      const double y_a = noisy(a_L), y_w = noisy(1.0 / D), y_k = noisy(kappa);
      if (o.P0_ratio) p.P0_ratio = y_p0;
      if (o.a_L_ratio) p.a_L_ratio = y_a;
      if (o.omega_b_edge_ratio) p.omega_b_edge_ratio = y_w;
      if (o.kappa_ratio) p.kappa_ratio = y_k;
      if (o.record_uncertainty && o.rel_noise > 0.0) p.rel_uncertainty = o.rel_noise;
      p.set = "synthetic";
      out.points.push_back(p);
    }
  }
  return out;
}

}  // namespace roughsphere::fitting
