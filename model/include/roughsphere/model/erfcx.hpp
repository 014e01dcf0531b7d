#pragma once
// The scaled complementary error function erfcx(x) = exp(x^2) erfc(x), which the C++ standard
// library lacks. Cooper-Mikic-Yovanovich's asperity radius (Eq. 5) and the microhardness (Eq. 6)
// need it for every separation: exp(x^2) * erfc(x) overflows (x > 26.6) or underflows erfc first
// (x > 27.2) long before erfcx itself leaves the double range (it only decays like 1/(x sqrt(pi))).
#include <cmath>

#include "roughsphere/model/constants.hpp"

namespace roughsphere {

namespace detail {

/// exp(x^2) with the rounding error of x*x recovered by an fma (x^2 = hi + lo exactly), so the
/// relative error stays near one ulp instead of growing like x^2 * eps.
inline double exp_of_square(double x) {
  const double hi = x * x;
  const double lo = std::fma(x, x, -hi);
  return std::exp(hi) * (1.0 + lo);
}

/// Asymptotic series erfcx(x) ~ 1/(x sqrt(pi)) sum_k (-1)^k (2k-1)!! / (2 x^2)^k, used for
/// x >= 26 where six terms leave a relative error below 1e-17.
inline double erfcx_asymptotic(double x) {
  const double v = 1.0 / (2.0 * x * x);
  const double series =
      1.0 - v * (1.0 - 3.0 * v * (1.0 - 5.0 * v * (1.0 - 7.0 * v * (1.0 - 9.0 * v * (1.0 - 11.0 * v)))));
  return series / (x * std::sqrt(pi));
}

}  // namespace detail

/// erfcx(x) = exp(x^2) erfc(x) for every double x. Relative accuracy a few ulp; +inf for
/// x < -26.6 (where the true value exceeds the double range), NaN for NaN.
inline double erfcx(double x) {
  if (std::isnan(x)) return x;
  if (x >= 26.0) return detail::erfcx_asymptotic(x);
  if (x >= 0.0) return detail::exp_of_square(x) * std::erfc(x);
  // x < 0: erfc(x) = 2 - erfc(-x), so erfcx(x) = 2 exp(x^2) - erfcx(-x) (no cancellation: the
  // first term dominates, erfcx(-x) <= 1).
  if (x < -26.6) return HUGE_VAL;
  return 2.0 * detail::exp_of_square(x) - erfcx(-x);
}

}  // namespace roughsphere
