#include "roughsphere/model/radial_grid.hpp"

#include <cmath>
#include <tuple>

#include "roughsphere/model/invalid_input.hpp"

namespace roughsphere {

bool RadialGridSpec::operator<(const RadialGridSpec& o) const {
  return std::tie(intervals, edge, width, concentration) <
         std::tie(o.intervals, o.edge, o.width, o.concentration);
}

std::vector<double> radial_grid_nodes(const RadialGridSpec& s) {
  require_in_range("intervals", s.intervals, "", 4, 20000);
  require_in_half_open("edge", s.edge, "", 0.0, 1.0, Open::lower);
  require_positive("width", s.width, "");
  require_in_range("concentration", s.concentration, "", 0.0, 1e4);

  // Cumulative node density C(xi) = xi + A w [atan((xi - xi_e)/w) + atan(xi_e/w)], C(0) = 0.
  const double A = s.concentration, w = s.width, e = s.edge;
  auto C = [&](double xi) { return xi + A * w * (std::atan((xi - e) / w) + std::atan(e / w)); };
  auto density = [&](double xi) {
    const double z = (xi - e) / w;
    return 1.0 + A / (1.0 + z * z);
  };
  const double total = C(1.0);
  const int N = s.intervals;
  std::vector<double> x(N + 1);
  x[0] = 0.0;
  x[N] = 1.0;
  double guess = 0.0;
  for (int j = 1; j < N; ++j) {
    const double target = total * j / N;
    // C is increasing and convex-concave: Newton from the previous node, kept inside a bracket.
    double lo = x[j - 1], hi = 1.0, xi = guess > lo ? guess : lo;
    for (int it = 0; it < 100; ++it) {
      const double f = C(xi) - target;
      if (f > 0) hi = xi; else lo = xi;
      double next = xi - f / density(xi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (std::abs(next - xi) <= 1e-15) { xi = next; break; }
      xi = next;
    }
    x[j] = xi;
    guess = xi + (xi - x[j - 1]);
  }
  return x;
}

}  // namespace roughsphere
