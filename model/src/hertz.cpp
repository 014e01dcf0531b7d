#include "roughsphere/model/hertz.hpp"

#include <cmath>

#include "roughsphere/model/invalid_input.hpp"

namespace roughsphere {

HertzResult hertz(const ContactParameters& c) {
  require_positive("rho_m", c.rho_m, "m");
  require_positive("Eprime_Pa", c.Eprime_Pa, "Pa");
  require_positive("load_N", c.load_N, "N");
  return hertz_unchecked(c.rho_m, c.Eprime_Pa, c.load_N);
}

double hertz_pressure_Pa(const HertzResult& h, double r_m) {
  const double x = r_m / h.a_H_m;
  return x < 1.0 ? h.P0_H_Pa * std::sqrt(1.0 - x * x) : 0.0;
}

double hertz_displacement_m(const HertzResult& h, double Eprime_Pa, double r_m) {
  const double a = h.a_H_m;
  const double r = std::abs(r_m);
  if (r <= a) return pi * h.P0_H_Pa * (2.0 * a * a - r * r) / (4.0 * a * Eprime_Pa);
  return h.P0_H_Pa / (2.0 * a * Eprime_Pa) *
         ((2.0 * a * a - r * r) * std::asin(a / r) + a * std::sqrt(r * r - a * a));
}

}  // namespace roughsphere
