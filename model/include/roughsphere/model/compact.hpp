#pragma once
// The compact model of Bahrami, Yovanovich & Culham (2005): the general pressure distribution
// (Eqs. 12-14), the correlations for P0' and a_L' (Eqs. 17, 18 or the alternative form), the edge
// deformation (Eq. 20) and the compliance (Eqs. 23, 24).
#include "roughsphere/model/contact.hpp"
#include "roughsphere/model/correlations.hpp"
#include "roughsphere/model/groups.hpp"
#include "roughsphere/model/hertz.hpp"
#include "roughsphere/model/status.hpp"

namespace roughsphere {

enum class RadiusCorrelation { eq18, alt };

struct CompactOptions {
  CorrelationCoefficients coefficients{};
  RadiusCorrelation radius_correlation = RadiusCorrelation::eq18;
};

struct CompactResult {
  SolveReport report;
  HertzResult hertz;
  DimensionlessGroups groups;
  double P0_ratio = 0.0;        ///< P0' = P0 / P0_H (Eq. 17) (dimensionless)
  double P0_Pa = 0.0;           ///< maximum pressure (Eq. 14) (Pa)
  double a_L_ratio = 0.0;       ///< a_L' = a_L / a_H (Eq. 18 or alternative) (dimensionless)
  double a_L_m = 0.0;           ///< contact radius a_L (m)
  double gamma = 0.0;           ///< exponent of the general profile (Eq. 13) (dimensionless)
  double omega_b_edge_m = 0.0;  ///< bulk deformation at the contact edge w_b(a_L) (Eq. 20) (m)
  double kappa_m = 0.0;         ///< compliance kappa (Eq. 23) (m)
  double kappa_ratio = 0.0;     ///< kappa' = kappa / kappa_H (Eq. 24) (dimensionless)
};

/// Evaluates the compact model. Throws InvalidInput on invalid parameters. When P0' falls below
/// the range Eq. 18 was fitted on (0.01), the numbers are still computed but the status is
/// outside_validity.
CompactResult compact_model(const ContactParameters& contact, const CompactOptions& options = {});

/// The general pressure distribution, Eq. 12: P(r) = P0 (1 - (r/a_L)^2)^gamma for r < a_L, else 0
/// (Pa).
double general_pressure_Pa(const CompactResult& result, double r_m);

/// Bulk displacement at the centre, from Eq. 19's closed form w_b'(0) = (pi/4) B(1/2, gamma + 1):
/// w_b(0) = P0 a_L B(1/2, gamma + 1) / E' (m).
double compact_center_deformation_m(const CompactResult& result, double Eprime_Pa);

}  // namespace roughsphere
