#pragma once
// Greenwood-Williamson's moments of the standard normal summit-height distribution:
//   F_n(h) = int_h^inf (x - h)^n phi(x) dx,   dF_n/dh = -n F_{n-1},
// needed for n = 3/2 (the asperity pressure of Greenwood-Tripp, docs/equations.md sec. 5), with
// dF_{3/2}/dh = -1.5 F_{1/2}.
namespace roughsphere {

struct NormalMoment {
  double value = 0.0;       ///< F_{3/2}(h)
  double derivative = 0.0;  ///< dF_{3/2}/dh = -1.5 F_{1/2}(h), the exact derivative of value
};

/// F_{3/2}(h) and its derivative for any h, fast (tens of ns): a quintic Hermite table of
/// F e^{h^2/2} on -8 <= h <= 37 (step 1/32, shipped from quadrature: normal_moment_table.hpp; relative error about
/// 1e-11), the asymptotic series E[(X + |h|)^{3/2}] below -8, and 0 above 37 (F < 1e-297).
NormalMoment normal_moment_3_2(double h);

/// F_n(h) e^{h^2/2} = (2 pi)^{-1/2} int_0^inf t^n exp(-t h - t^2/2) dt by tanh-sinh quadrature,
/// for n > -1 and -30 <= h <= 60: slow, the reference the table is built from.
double scaled_normal_moment_quadrature(double n, double h);

}  // namespace roughsphere
