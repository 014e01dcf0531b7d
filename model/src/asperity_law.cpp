#include "roughsphere/model/asperity_law.hpp"

namespace roughsphere {

double AsperityLaw::separation_for_pressure(double P_Pa, double scale_m) const {
  // P is non-increasing in Y: find Y with P(Y) = P_Pa by bisection on a bracket grown in steps
  // of the separation scale (sqrt(2) sigma or sigma).
  auto P = [&](double Y) {
    double p, dp;
    evaluate(&Y, &p, &dp, 1);
    return p;
  };
  const double floor = softening_separation_m();
  double hi = scale_m;
  for (int i = 0; i < 60 && P(hi) > P_Pa; ++i) hi *= 2.0;
  double lo = -scale_m;
  for (int i = 0; i < 60 && P(lo) < P_Pa; ++i) {
    lo *= 2.0;
    if (lo < floor) return floor;
  }
  for (int i = 0; i < 100 && hi - lo > 1e-12 * scale_m; ++i) {
    const double mid = 0.5 * (lo + hi);
    (P(mid) > P_Pa ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace roughsphere
