#include "roughsphere/model/compact.hpp"

#include <cmath>
#include <string>

#include "roughsphere/model/compact_template.hpp"
#include "roughsphere/model/constants.hpp"
#include "roughsphere/model/invalid_input.hpp"
#include "roughsphere/model/parameter_ranges.hpp"

namespace roughsphere {

CompactResult compact_model(const ContactParameters& contact, const CompactOptions& options) {
  validate(contact);
  const CorrelationCoefficients& c = options.coefficients;

  CompactResult out;
  const CompactValues<double> v =
      compact_values(contact.rho_m, contact.Eprime_Pa, contact.sigma_m, contact.load_N, options);
  out.hertz.a_H_m = v.a_H_m;
  out.hertz.P0_H_Pa = v.P0_H_Pa;
  out.hertz.kappa_H_m = v.kappa_H_m;
  out.hertz.omega_center_m = v.kappa_H_m;     // Eq. 21: a_H^2 / rho
  out.hertz.omega_edge_m = 0.5 * v.kappa_H_m;  // Eq. 22: a_H^2 / (2 rho)
  out.groups = {v.alpha, v.tau};
  const double alpha = v.alpha;
  out.P0_ratio = v.P0_ratio;
  out.a_L_ratio = v.a_L_ratio;
  out.gamma = v.gamma;
  out.P0_Pa = v.P0_Pa;
  out.a_L_m = v.a_L_m;
  out.kappa_ratio = v.kappa_ratio;
  out.kappa_m = v.kappa_m;
  out.omega_b_edge_m = v.omega_b_edge_m;

  if (const auto tau_problem = ranges::check(ranges::tau, out.groups.tau, "tau")) {
    // tau = rho / a_H below 1: the Hertz contact would be wider than the sphere's radius, outside
    // every case the correlations were fitted on (and outside half-space theory).
    out.report.status = Status::outside_validity;
    out.report.message = *tau_problem;
  } else if (out.P0_ratio < c.eq18_lower_limit) {
    out.report.status = Status::outside_validity;
    out.report.message = "P0' = " + format_number(out.P0_ratio) +
                         " is below 0.01, the smallest value Eqs. 17-18 were fitted on (alpha = " +
                         format_number(alpha) + " is too rough for the compact model)";
  } else if (!(out.a_L_m > 0.0 && std::isfinite(out.a_L_m)) ||
             !(out.P0_Pa > 0.0 && std::isfinite(out.P0_Pa))) {
    // Coefficients a file supplied can drive the correlations out of physics (a negative Eq. 17
    // factor gives P0' > 1 or < 0, an Eq. 18 upper branch below zero a negative radius): such a
    // result is never marked converged.
    out.report.status = Status::outside_validity;
    out.report.message = "the coefficients give a contact radius a_L = " + format_number(out.a_L_m) +
                         " m and a peak pressure P0 = " + format_number(out.P0_Pa) +
                         " Pa: both must be finite and > 0";
  } else if (!(out.gamma > -1.0) || !std::isfinite(out.kappa_m)) {
    out.report.status = Status::outside_validity;
    out.report.message = "the coefficients give a non-integrable profile (gamma = " +
                         format_number(out.gamma) + ")";
  }
  return out;
}

double general_pressure_Pa(const CompactResult& r, double r_m) {
  const double xi = r_m / r.a_L_m;
  return std::abs(xi) < 1.0 ? r.P0_Pa * std::pow(1.0 - xi * xi, r.gamma) : 0.0;
}

double compact_center_deformation_m(const CompactResult& r, double Eprime_Pa) {
  // B(1/2, g + 1) = Gamma(1/2) Gamma(g + 1) / Gamma(g + 3/2), through lgamma for large gamma.
  const double g = r.gamma;
  const double beta = std::exp(std::lgamma(0.5) + std::lgamma(g + 1.0) - std::lgamma(g + 1.5));
  return r.P0_Pa * r.a_L_m * beta / Eprime_Pa;
}

}  // namespace roughsphere
