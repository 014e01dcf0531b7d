#include "roughsphere/model/extended.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "roughsphere/model/constants.hpp"
#include "roughsphere/model/invalid_input.hpp"
#include "roughsphere/model/parameter_ranges.hpp"

namespace roughsphere {
namespace {

/// "" when lo <= x <= hi (with a relative slack of 1e-9 for values printed and read back).
std::string range_problem(const char* name, double x, double lo, double hi) {
  const double slack = 1e-9 * std::max(std::abs(lo), std::abs(hi));
  if (x >= lo - slack && x <= hi + slack) return "";
  return std::string(name) + " = " + format_number(x) + " is outside the extended model's fitted range [" +
         format_number(lo) + ", " + format_number(hi) + "]";
}

}  // namespace

double extended_h(const ContactParameters& contact, const MicrohardnessParameters& hardness) {
  // Eq. 6 with d_v = sqrt(2 pi) a_s and a_s = sqrt(8/pi) (sigma/m) erfcx(lambda): the factor that
  // does not depend on lambda is c1 (4 sigma / (m d0))^c2, d0 = 1 um.
  return hardness.c1_Pa * correlation::power(4.0 * contact.sigma_m / (contact.slope * 1e-6), hardness.c2) /
         contact.Eprime_Pa;
}

ExtendedResult extended_model(const ContactParameters& contact, const MicrohardnessParameters& hardness,
                              const ExtendedOptions& options) {
  validate(contact);
  // The checks of the plastic law's constructor (cmy_plastic_law.cpp), without its lambda* root.
  ranges::require(ranges::c1_Pa, hardness.c1_Pa);  // the one table, as the full model's law
  ranges::require(ranges::c2, hardness.c2);
  require_positive("sigma_m", contact.sigma_m, "m");
  require_positive("slope", contact.slope, "(dimensionless)");
  const ExtendedCoefficients& k = options.coefficients;

  ExtendedResult out;
  out.hertz = hertz_unchecked(contact.rho_m, contact.Eprime_Pa, contact.load_N);
  out.groups = groups_of(contact, out.hertz);
  const double alpha = out.groups.alpha;
  const double tau = out.groups.tau;
  out.h = extended_h(contact, hardness);
  out.hardness_ratio = correlation::extended::hardness_ratio(tau, out.h);

  const auto parts = correlation::extended::p0_parts(alpha, out.hardness_ratio, hardness.c2, k.p0);
  out.P0_ratio = parts.P0_ratio;
  out.a_L_ratio = correlation::extended::a_L_ratio(parts, k.radius);
  out.gamma = correlation::gamma_eq13(out.P0_ratio, out.a_L_ratio);
  out.P0_Pa = out.P0_ratio * out.hertz.P0_H_Pa;  // = (1 + gamma) F / (pi a_L^2), Eq. 14
  out.a_L_m = out.a_L_ratio * out.hertz.a_H_m;

  const double D = 1.0 / correlation::extended::edge_ratio(out.gamma, k.edge);  // Eq. 20's D
  out.kappa_ratio = correlation::kappa_ratio_eq24(out.P0_ratio, out.a_L_ratio, D);
  out.kappa_m = out.kappa_ratio * out.hertz.kappa_H_m;
  out.omega_b_edge_m = 4.0 * out.P0_Pa * out.a_L_m / (pi * contact.Eprime_Pa * D);  // Eq. 20

  using E = ExtendedEnvelope;
  std::string problem = range_problem("alpha", alpha, E::alpha_min, E::alpha_max);
  if (problem.empty()) problem = range_problem("tau", tau, E::tau_min, E::tau_max);
  if (problem.empty()) problem = range_problem("c2", hardness.c2, E::c2_min, E::c2_max);
  if (problem.empty())
    problem = range_problem("c1/E'", hardness.c1_Pa / contact.Eprime_Pa, E::c1_over_Eprime_min, E::c1_over_Eprime_max);
  if (!problem.empty()) {
    out.report.status = Status::outside_validity;
    out.report.message = problem;
  } else if (!std::isfinite(out.kappa_m) || !(out.gamma > -1.0)) {
    out.report.status = Status::outside_validity;
    out.report.message = "the coefficients give a non-integrable profile (gamma = " + format_number(out.gamma) + ")";
  }
  return out;
}

}  // namespace roughsphere
