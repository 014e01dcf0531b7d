#pragma once
// A data set's points as contacts: the effective contact at each load (E' from Eq. 1 or as given),
// the set's microhardness for the full model, Hertz's radius and the groups alpha (Eq. 4) and
// tau (Eq. 16) per point, and the readings normalised by Hertz (a_L' = a_L / a_H,
// kappa' = kappa / kappa_H) that `fit` fits.
#include <optional>
#include <vector>

#include "roughsphere/datasets/dataset.hpp"
#include "roughsphere/model/contact.hpp"
#include "roughsphere/model/full_model.hpp"

namespace roughsphere::validation {

/// The effective contact of a set at one load: rho, E' (the given E' when the set gives one,
/// else Eq. 1 of E1, nu1, E2, nu2), sigma, m and the load.
ContactParameters contact_of(const datasets::DataSet& set, double load_N);

/// The set's microhardness for the full plastic model: c1 and c2 when given, else a constant
/// H_mic; nullopt when it gives neither.
std::optional<MicrohardnessParameters> hardness_of(const datasets::DataSet& set);

struct PointGroups {
  double a_H_m = 0.0;      ///< Hertz contact radius (m)
  double kappa_H_m = 0.0;  ///< Hertz compliance (m)
  double alpha = 0.0;      ///< sigma rho / a_H^2 (dimensionless)
  double tau = 0.0;        ///< rho / a_H (dimensionless)
};

/// Hertz radius and compliance, alpha and tau of every point. Throws InvalidInput when the set's
/// parameters are outside what the model accepts.
std::vector<PointGroups> point_groups(const datasets::DataSet& set);

/// One point normalised by Hertz, with each reading's relative standard uncertainty.
struct NormalisedPoint {
  double alpha = 0.0, tau = 0.0;
  std::optional<double> a_L_ratio, kappa_ratio;                       ///< a_L / a_H, kappa / kappa_H
  std::optional<double> a_L_rel_uncertainty, kappa_rel_uncertainty;  ///< u(a_L) / a_L, u(kappa) / kappa
};

/// Every point of a set normalised by Hertz: a quantity the set does not measure is nullopt, and
/// each quantity's uncertainty is its own reading's (never the other quantity's).
std::vector<NormalisedPoint> normalised_points(const datasets::DataSet& set);

}  // namespace roughsphere::validation
