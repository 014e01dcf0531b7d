#pragma once
#include <cmath>

#include "roughsphere/model/constants.hpp"
#include "roughsphere/model/hertz.hpp"

namespace roughsphere {

inline HertzResult hertz_unchecked(double rho_m, double Eprime_Pa, double load_N) {
  HertzResult h;
  // exp(ln(x)/3) rather than cbrt: glibc's cbrt measured 24 ns against 8 ns here, for an error of
  // a few ulps.
  h.a_H_m = std::exp(std::log(0.75 * load_N * rho_m / Eprime_Pa) * (1.0 / 3.0));
  // P0_H = 1.5 F / (pi a_H^2) = 2 a_H E' / (pi rho): the second form needs no division by a_H^2.
  h.P0_H_Pa = 2.0 * h.a_H_m * Eprime_Pa / (pi * rho_m);
  h.kappa_H_m = h.a_H_m * h.a_H_m / rho_m;
  h.omega_center_m = h.kappa_H_m;
  h.omega_edge_m = 0.5 * h.kappa_H_m;
  return h;
}

}  // namespace roughsphere
