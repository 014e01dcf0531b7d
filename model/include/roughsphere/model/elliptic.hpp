#pragma once
// Complete elliptic integral of the first kind, K, evaluated from the complementary modulus
// k' = sqrt(1 - k^2). Near the logarithmic singularity (k -> 1) callers can form k' directly
// (for the half-space kernel, k' = |r - s| / (r + s)) and so never lose digits to 1 - k^2.
#include <cmath>

#include "roughsphere/model/constants.hpp"

namespace roughsphere {

/// K(k) = pi / (2 AGM(1, k')) for 0 < k' <= 1. Quadratic convergence; at most about 12 steps for
/// k' down to 1e-300. Returns +inf at k' = 0.
inline double elliptic_K_from_complement(double k_complement) {
  if (!(k_complement > 0.0)) return HUGE_VAL;
  double a = 1.0;
  double b = k_complement;
  for (int i = 0; i < 64 && a - b > 2e-16 * a; ++i) {
    const double next_a = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = next_a;
  }
  return pi / (a + b);  // pi / (2 AGM), with AGM = (a + b) / 2 at convergence
}

/// K(k) for 0 <= k < 1 (the modulus convention of std::comp_ellint_1, not scipy's parameter).
inline double elliptic_K(double k) {
  // 1 - k^2 = (1 - k)(1 + k) keeps the digits that k close to 1 would lose.
  return elliptic_K_from_complement(std::sqrt((1.0 - k) * (1.0 + k)));
}

}  // namespace roughsphere
