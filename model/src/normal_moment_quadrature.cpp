// The reference computations of the normal moments by quadrature: slow, the source of the shipped
// table (normal_moment_table.hpp). Kept apart from the table's lookup so that the generator of
// the table (model/tools/print_normal_moment_table.cpp) builds from this file alone.
#include <cmath>

#include "roughsphere/model/constants.hpp"
#include "roughsphere/model/normal_moment_table.hpp"
#include "roughsphere/model/normal_moments.hpp"
#include "roughsphere/model/tanh_sinh.hpp"

namespace roughsphere {

double scaled_normal_moment_quadrature(double n, double h) {
  // The integrand peaks at t = max(0, -h); beyond t = peak + 14 it is below e^{-98} of its peak.
  const double peak = h < 0.0 ? -h : 0.0;
  const double split = peak > 1.0 ? peak : 1.0;
  const double end = peak + 14.0;
  // exp(-t h - t^2/2) relative to the peak value exp(h^2/2) for h < 0 is exp(-(t + h)^2 / 2):
  // written that way it never overflows; the factor exp(h^2/2) is put back at the end.
  const double shift = h < 0.0 ? 0.5 * h * h : 0.0;
  auto f = [&](double t, double from_a, double) {
    const double tt = t == 0.0 ? from_a : t;
    return std::pow(tt, n) * std::exp(-tt * h - 0.5 * tt * tt - shift);
  };
  double sum = integrate_tanh_sinh(f, 0.0, split, 1e-14, 12).value;
  sum += integrate_tanh_sinh(
             [&](double t, double, double) {
               return std::pow(t, n) * std::exp(-t * h - 0.5 * t * t - shift);
             },
             split, end, 1e-14, 12)
             .value;
  return sum * std::exp(shift) / std::sqrt(2.0 * pi);
}

// G = F_{3/2} s(h) with its first two derivatives, s = e^{h^2/2} for h > 0 (G then decays only
// algebraically, so the table keeps its relative accuracy in the tail) and s = 1 for h <= 0
// (where F itself grows only like |h|^1.5). h = 0 is a node, so each cell holds a smooth
// function. Derivatives from dF_n/dh = -n F_{n-1} and F_{-1/2} = 2 (F_{3/2} + h F_{1/2}):
// F' = -1.5 F_{1/2}, F'' = 1.5 (F_{3/2} + h F_{1/2}).
NormalMomentNode normal_moment_node_by_quadrature(std::size_t i) {
  const double h = normal_moment_table_lo + static_cast<double>(i) * normal_moment_table_step;
  const double unscale = h > 0.0 ? 1.0 : std::exp(-0.5 * h * h);
  const double F = scaled_normal_moment_quadrature(1.5, h) * unscale;  // times s(h)
  const double F12 = scaled_normal_moment_quadrature(0.5, h) * unscale;
  const double d1 = -1.5 * F12, d2 = 1.5 * (F + h * F12);
  if (h > 0.0)  // (F s)' = (F' + h F) s, (F s)'' = (F'' + 2 h F' + (1 + h^2) F) s
    return {F, d1 + h * F, d2 + 2.0 * h * d1 + (1.0 + h * h) * F};
  return {F, d1, d2};
}

}  // namespace roughsphere
