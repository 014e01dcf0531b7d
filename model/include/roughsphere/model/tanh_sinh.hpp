#pragma once
// Tanh-sinh (double-exponential) quadrature on a finite interval [a, b]. It converges
// exponentially even with integrable endpoint singularities (the logarithm of the elliptic kernel,
// (1 - s)^gamma at the edge of a pressure profile). The integrand receives the abscissa and its
// distances from both ends, computed without cancellation, so a kernel that is singular at an end
// can be evaluated accurately right next to it.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cmath>

#include "roughsphere/model/constants.hpp"

namespace roughsphere {

struct QuadratureResult {
  double value = 0.0;
  double error_estimate = 0.0;  ///< |difference between the last two levels| (absolute)
  int evaluations = 0;
  bool converged = false;
};

/// Two integrals taken on the same nodes, for integrands that share their costly part (the
/// influence operator's two hat functions against one elliptic kernel).
struct QuadraturePair {
  double first = 0.0, second = 0.0;
  QuadraturePair operator+(const QuadraturePair& o) const { return {first + o.first, second + o.second}; }
  QuadraturePair& operator+=(const QuadraturePair& o) { return *this = *this + o; }
  friend QuadraturePair operator*(double k, const QuadraturePair& p) { return {k * p.first, k * p.second}; }
};

namespace detail {

// t beyond 4.5 puts nodes within exp(-pi sinh 4.5 ) ~ 1e-61 of an end with weights below 1e-55.
inline constexpr double tanh_sinh_t_max = 4.5;

/// A node's exp(2u), u = (pi/2) sinh t, and weight (pi/2) cosh t / cosh^2 u.
struct TanhSinhNode {
  double exp_2u, weight;
};
inline TanhSinhNode tanh_sinh_node(double t) {
  const double u = 0.5 * pi * std::sinh(t);
  const double cosh_u = std::cosh(u);
  return {std::exp(2.0 * u), 0.5 * pi * std::cosh(t) / (cosh_u * cosh_u)};
}
// Levels 0..6 (t = k / 64, 289 nodes), computed once per process (tens of microseconds): most
// integrals converge by level 6, and building deeper levels would cost more than it saves.
inline constexpr int tanh_sinh_table_level = 6;
inline constexpr double tanh_sinh_table_steps = 64.0;
inline const TanhSinhNode* tanh_sinh_node_table() {
  static const std::array<TanhSinhNode, 289> table = [] {
    std::array<TanhSinhNode, 289> a{};
    for (std::size_t k = 0; k < a.size(); ++k) a[k] = tanh_sinh_node(static_cast<double>(k) / tanh_sinh_table_steps);
    return a;
  }();
  return table.data();
}

/// The levels of the quadrature for a value type V (double, QuadraturePair) on b > a: after
/// each level, accept(estimate, level) says whether to stop (level 0 is the first estimate).
template <class V, class F, class Accept>
void tanh_sinh_levels(const F& f, double a, double b, int max_level, int& evaluations, const Accept& accept) {
  const double half = 0.5 * (b - a);
  const double centre = 0.5 * (a + b);
  // One node pair at +-t: abscissas centre +- half * tanh(u), u = (pi/2) sinh t. The distance to
  // the nearer end is half * (1 - tanh u) = 2 half / (exp(2u) + 1), formed without cancellation.
  auto pair_at = [&](const TanhSinhNode& node) {
    const double near = 2.0 * half / (node.exp_2u + 1.0);  // distance of each node to its nearer end
    const double far = 2.0 * half - near;
    // right node: x = b - near; left node: x = a + near
    return node.weight * (f(b - near, far, near) + f(a + near, near, far));
  };
  // The nodes of the first levels are the same for every interval: taken from a table.
  const TanhSinhNode* table = tanh_sinh_node_table();
  auto pair_sum = [&](double t, int level) {
    return level <= tanh_sinh_table_level ? pair_at(table[static_cast<int>(t * tanh_sinh_table_steps)])
                                          : pair_at(tanh_sinh_node(t));
  };
  double h = 1.0;
  V sum = (0.5 * pi) * f(centre, half, half);  // t = 0: weight pi/2
  evaluations = 1;
  for (double t = h; t <= tanh_sinh_t_max; t += h) {
    sum += pair_sum(t, 0);
    evaluations += 2;
  }
  if (accept((half * h) * sum, 0)) return;
  for (int level = 1; level <= max_level; ++level) {
    h *= 0.5;
    for (double t = h; t <= tanh_sinh_t_max; t += 2.0 * h) {  // the new (odd) nodes only
      sum += pair_sum(t, level);
      evaluations += 2;
    }
    if (accept((half * h) * sum, level)) return;
  }
}

/// One component's stopping rule: two successive levels agree to rel_tol (relative to the value,
/// or absolutely if the value is 0). Returns true once converged.
struct TanhSinhComponent {
  double estimate = 0.0, error = 0.0;
  bool converged = false;
  bool take(double next, int level, double rel_tol) {
    if (level > 0) {
      error = std::abs(next - estimate);
      converged = error <= rel_tol * std::abs(next) || (next == 0.0 && level > 2);
    }
    estimate = next;
    return converged;
  }
};

}  // namespace detail

/// f(x, x - a, b - x) -> double.  Levels halve the step; stops when two successive levels agree
/// to rel_tol (relative to the value, or absolutely if the value is 0).
template <class F>
QuadratureResult integrate_tanh_sinh(const F& f, double a, double b, double rel_tol = 1e-13,
                                     int max_level = 10) {
  QuadratureResult out;
  if (!(0.5 * (b - a) > 0.0)) {
    out.converged = true;
    return out;
  }
  detail::TanhSinhComponent c;
  detail::tanh_sinh_levels<double>(f, a, b, max_level, out.evaluations,
                                   [&](double next, int level) { return c.take(next, level, rel_tol); });
  out.value = c.estimate;
  out.error_estimate = c.error;
  out.converged = c.converged;
  return out;
}

/// f(x, x - a, b - x) -> QuadraturePair: both integrals on the same nodes. Each component stops
/// at the level where it alone would (so each equals integrate_tanh_sinh of that component, bit
/// for bit); the pass ends when both have.
template <class F>
QuadraturePair integrate_tanh_sinh_pair(const F& f, double a, double b, double rel_tol = 1e-13,
                                        int max_level = 10) {
  if (!(0.5 * (b - a) > 0.0)) return {};
  detail::TanhSinhComponent first, second;
  int evaluations = 0;
  detail::tanh_sinh_levels<QuadraturePair>(f, a, b, max_level, evaluations, [&](const QuadraturePair& next, int level) {
    const bool done_first = first.converged || first.take(next.first, level, rel_tol);
    const bool done_second = second.converged || second.take(next.second, level, rel_tol);
    return done_first && done_second;
  });
  return {first.estimate, second.estimate};
}

}  // namespace roughsphere
