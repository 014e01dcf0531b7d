#pragma once
// The inputs of a sphere-on-rough-flat contact, as effective (combined) properties in SI units,
// and the helpers that combine two bodies into them (Eq. 1 and the root-sum-square rules).
#include <limits>

namespace roughsphere {

/// An elastic body: Young's modulus and Poisson's ratio.
struct ElasticMaterial {
  double E_Pa = 0.0;  ///< Young's modulus (Pa)
  double nu = 0.0;    ///< Poisson's ratio (dimensionless), -1 < nu < 0.5
};

/// One contact, in effective properties. Every field is SI; slope is dimensionless.
struct ContactParameters {
  double rho_m = 0.0;      ///< effective radius of curvature rho, 1/rho = 1/rho1 + 1/rho2 (m)
  double Eprime_Pa = 0.0;  ///< effective elastic modulus E' (Eq. 1) (Pa)
  double sigma_m = 0.0;    ///< effective RMS roughness sigma = sqrt(sigma1^2 + sigma2^2) (m)
  double slope = 0.0;      ///< effective mean absolute asperity slope m (dimensionless)
  double load_N = 0.0;     ///< normal load F (N)
};

/// Eq. 1: 1/E' = (1 - nu1^2)/E1 + (1 - nu2^2)/E2. Throws InvalidInput on bad moduli or ratios.
double effective_modulus_Pa(const ElasticMaterial& body1, const ElasticMaterial& body2);

/// 1/rho = 1/rho1 + 1/rho2; pass infinity for a flat (rho2 = inf gives rho = rho1).
double effective_radius_m(double rho1_m,
                          double rho2_m = std::numeric_limits<double>::infinity());

/// Root-sum-square combination used for both roughness and slope: sqrt(x1^2 + x2^2).
double root_sum_square(double x1, double x2);

/// Lambert & Fletcher's slope correlation m = 0.076 (sigma / 1 um)^0.52 (sigma in micrometres
/// inside the correlation; the argument is in metres).
double lambert_fletcher_slope(double sigma_m);

/// Validates a contact: rho, E', load > 0; sigma >= 0 (sigma = 0 is the smooth, Hertz case);
/// slope > 0 when sigma > 0. Plausibility bounds catch unit slips (sigma in micrometres typed as
/// metres): sigma <= 1 mm and sigma < rho.
void validate(const ContactParameters& contact);

}  // namespace roughsphere
