#include "roughsphere/model/asperity_law.hpp"

#include <cmath>

namespace roughsphere {

double AsperityLaw::separation_for_pressure(double P_Pa, double scale_m) const {
  // P is non-increasing in Y: bracket the root of ln P(Y) - ln P_Pa by steps of the separation
  // scale (sqrt(2) sigma or sigma), then Newton on the logarithm (nearly linear in Y for the
  // exponential tails of both laws), falling back to bisection whenever Newton leaves the bracket.
  auto eval = [&](double Y, double& dP) {
    double p;
    evaluate(&Y, &p, &dP, 1);
    return p;
  };
  double dP;
  const double floor = softening_separation_m();
  double hi = scale_m;
  for (int i = 0; i < 60 && eval(hi, dP) > P_Pa; ++i) hi *= 2.0;
  double lo = -scale_m;
  for (int i = 0; i < 60 && eval(lo, dP) < P_Pa; ++i) {
    lo *= 2.0;
    if (lo < floor) return floor;
  }
  const double target = std::log(P_Pa);
  double Y = 0.5 * (lo + hi);
  for (int i = 0; i < 200 && hi - lo > 1e-13 * scale_m; ++i) {
    const double P = eval(Y, dP);
    if (P > P_Pa) lo = Y; else hi = Y;
    double next = 0.5 * (lo + hi);
    if (P > 0.0 && dP < 0.0) {
      const double newton = Y - (std::log(P) - target) * P / dP;
      if (newton > lo && newton < hi) next = newton;
    }
    if (std::abs(next - Y) <= 1e-14 * scale_m) return next;
    Y = next;
  }
  return Y;
}

}  // namespace roughsphere
