#pragma once
// The extended compact model (docs/extended-model.md): P0', a_L' and kappa' in closed form as
// functions of alpha, c2 and the hardness ratio H' = pi tau h / 2 (extended_correlations.hpp),
// fitted by this project to its full plastic model; the profile is Eq. 12 with gamma from Eq. 13,
// P0 from Eq. 14, the edge deformation and compliance from Eqs. 20, 23, 24 (Eq. 20 refitted).
#include "roughsphere/model/cmy_plastic_law.hpp"
#include "roughsphere/model/compact.hpp"
#include "roughsphere/model/extended_correlations.hpp"

namespace roughsphere {

struct ExtendedOptions {
  ExtendedCoefficients coefficients{};
};

/// The envelope the extended model was fitted and tested on (docs/extended-model.md).
struct ExtendedEnvelope {
  static constexpr double alpha_min = 1e-3, alpha_max = 100.0;
  static constexpr double tau_min = 20.0, tau_max = 1e4;
  static constexpr double c2_min = -0.5, c2_max = 0.0;
  /// c1 / E' (H_mic / E' for a constant microhardness), the fitted sweep's range (issue 15).
  static constexpr double c1_over_Eprime_min = 0.005, c1_over_Eprime_max = 0.2;
};

struct ExtendedResult : CompactResult {
  double h = 0.0;               ///< c1 (4 sigma / (m 1 um))^c2 / E' (dimensionless)
  double hardness_ratio = 0.0;  ///< H' = pi tau h / 2 (H_mic / P0_H for c2 = 0) (dimensionless)
};

/// h = c1 (4 sigma / (m 1 um))^c2 / E', the only way the plastic law's hardness enters (with tau).
double extended_h(const ContactParameters& contact, const MicrohardnessParameters& hardness);

/// Evaluates the extended model. Throws InvalidInput on an invalid contact or hardness. Outside
/// the fitted envelope (alpha, tau, c2, c1/E') the numbers are computed but the status is
/// outside_validity, naming the value and the range.
ExtendedResult extended_model(const ContactParameters& contact, const MicrohardnessParameters& hardness,
                              const ExtendedOptions& options = {});

}  // namespace roughsphere
