#pragma once
// Tanh-sinh (double-exponential) quadrature on a finite interval [a, b]. It converges
// exponentially even with integrable endpoint singularities (the logarithm of the elliptic kernel,
// (1 - s)^gamma at the edge of a pressure profile). The integrand receives the abscissa and its
// distances from both ends, computed without cancellation, so a kernel that is singular at an end
// can be evaluated accurately right next to it.
#include <cmath>

#include "roughsphere/model/constants.hpp"

namespace roughsphere {

struct QuadratureResult {
  double value = 0.0;
  double error_estimate = 0.0;  ///< |difference between the last two levels| (absolute)
  int evaluations = 0;
  bool converged = false;
};

/// f(x, x - a, b - x) -> double.  Levels halve the step; stops when two successive levels agree
/// to rel_tol (relative to the value, or absolutely if the value is 0).
template <class F>
QuadratureResult integrate_tanh_sinh(const F& f, double a, double b, double rel_tol = 1e-13,
                                     int max_level = 10) {
  QuadratureResult out;
  const double half = 0.5 * (b - a);
  const double centre = 0.5 * (a + b);
  if (!(half > 0.0)) {
    out.converged = true;
    return out;
  }
  // t beyond 4.5 puts nodes within exp(-pi sinh 4.5 ) ~ 1e-61 of an end with weights below 1e-55.
  constexpr double t_max = 4.5;

  // One node pair at +-t: abscissas centre +- half * tanh(u), u = (pi/2) sinh t. The distance to
  // the nearer end is half * (1 - tanh u) = 2 half / (exp(2u) + 1), formed without cancellation.
  auto pair_sum = [&](double t) {
    const double u = 0.5 * pi * std::sinh(t);
    const double e = std::exp(2.0 * u);
    const double near = 2.0 * half / (e + 1.0);  // distance of each node to its nearer end
    const double far = 2.0 * half - near;
    const double cosh_u = std::cosh(u);
    const double weight = 0.5 * pi * std::cosh(t) / (cosh_u * cosh_u);
    // right node: x = b - near; left node: x = a + near
    return weight * (f(b - near, far, near) + f(a + near, near, far));
  };

  double h = 1.0;
  double sum = 0.5 * pi * f(centre, half, half);  // t = 0: weight pi/2
  out.evaluations = 1;
  for (double t = h; t <= t_max; t += h) {
    sum += pair_sum(t);
    out.evaluations += 2;
  }
  double estimate = half * h * sum;
  for (int level = 1; level <= max_level; ++level) {
    h *= 0.5;
    for (double t = h; t <= t_max; t += 2.0 * h) {  // the new (odd) nodes only
      sum += pair_sum(t);
      out.evaluations += 2;
    }
    const double next = half * h * sum;
    out.error_estimate = std::abs(next - estimate);
    estimate = next;
    if (out.error_estimate <= rel_tol * std::abs(estimate) || (estimate == 0.0 && level > 2)) {
      out.converged = true;
      break;
    }
  }
  out.value = estimate;
  return out;
}

}  // namespace roughsphere
