#include "roughsphere/model/bulk_deformation.hpp"

#include <cmath>

#include "roughsphere/model/elliptic.hpp"
#include "roughsphere/model/invalid_input.hpp"

namespace roughsphere {

double bulk_deformation_ratio_center(double gamma) {
  return 0.25 * pi * std::exp(std::lgamma(0.5) + std::lgamma(gamma + 1.0) - std::lgamma(gamma + 1.5));
}

QuadratureResult bulk_deformation_ratio_eq19(double xi, double gamma) {
  require_in_range("xi", xi, "(dimensionless)", 0.0, 1.0);
  require_in_range("gamma", gamma, "(dimensionless)", 0.0, 50.0);
  if (xi == 0.0) {
    QuadratureResult closed;
    closed.value = bulk_deformation_ratio_center(gamma);
    closed.converged = true;
    return closed;
  }
  constexpr double rel_tol = 1e-13;

  // Inner piece, 0 <= s <= xi: the singular end is b = xi, so xi - s = distance to b.
  auto inner = [&](double s, double /*from_0*/, double to_xi) {
    const double one_minus_s2 = (1.0 - s) * (1.0 + s);
    return std::pow(one_minus_s2, gamma) * s / (xi + s) *
           elliptic_K_from_complement(to_xi / (xi + s));
  };
  // Outer piece, xi <= s <= 1: the singular end is a = xi; 1 - s = distance to b = 1.
  auto outer = [&](double s, double from_xi, double to_1) {
    const double one_minus_s2 = to_1 * (1.0 + s);
    return std::pow(one_minus_s2, gamma) * s / (xi + s) *
           elliptic_K_from_complement(from_xi / (xi + s));
  };

  const QuadratureResult a = integrate_tanh_sinh(inner, 0.0, xi, rel_tol);
  QuadratureResult out = a;
  if (xi < 1.0) {
    const QuadratureResult b = integrate_tanh_sinh(outer, xi, 1.0, rel_tol);
    out.value += b.value;
    out.error_estimate += b.error_estimate;
    out.evaluations += b.evaluations;
    out.converged = a.converged && b.converged;
  }
  return out;
}

}  // namespace roughsphere
