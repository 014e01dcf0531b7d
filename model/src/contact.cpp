#include "roughsphere/model/contact.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "roughsphere/model/contact_template.hpp"
#include "roughsphere/model/invalid_input.hpp"
#include "roughsphere/model/parameter_ranges.hpp"

namespace roughsphere {

double effective_modulus_Pa(const ElasticMaterial& body1, const ElasticMaterial& body2) {
  ranges::require(ranges::E_Pa, body1.E_Pa, "E1_Pa");
  ranges::require(ranges::E_Pa, body2.E_Pa, "E2_Pa");
  ranges::require(ranges::nu, body1.nu, "nu1");
  ranges::require(ranges::nu, body2.nu, "nu2");
  return effective_modulus_eq1(body1.E_Pa, body1.nu, body2.E_Pa, body2.nu);
}

double effective_radius_m(double rho1_m, double rho2_m) {
  ranges::require(ranges::rho_body_m, rho1_m, "rho1_m");
  // +inf (a flat) is allowed; zero, negative, NaN and finite radii beyond the table's are not.
  if (rho2_m != std::numeric_limits<double>::infinity())
    ranges::require(ranges::rho_body_m, rho2_m, "rho2_m");
  return effective_radius_of(rho1_m, rho2_m);
}

double root_sum_square(double x1, double x2) { return std::hypot(x1, x2); }

double lambert_fletcher_slope(double sigma_m) {
  require_positive("sigma_m", sigma_m, "m");
  return lambert_fletcher_slope_of(sigma_m);
}

void validate(const ContactParameters& c) {
  // Plausibility bounds from the one table (parameter_ranges.hpp), which import, validate,
  // sweep and scenes check too.
  ranges::require(ranges::rho_m, c.rho_m);
  ranges::require(ranges::Eprime_Pa, c.Eprime_Pa);
  ranges::require(ranges::load_N, c.load_N);
  ranges::require(ranges::sigma_m, c.sigma_m);
  if (c.sigma_m >= c.rho_m)
    throw InvalidInput("sigma_m", "sigma_m = " + format_number(c.sigma_m) +
                                      " m is not smaller than rho_m = " + format_number(c.rho_m) +
                                      " m: the roughness must be much smaller than the radius");
  if (c.sigma_m > 0.0) ranges::require(ranges::slope, c.slope);
}

}  // namespace roughsphere
