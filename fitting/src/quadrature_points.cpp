// Eq. 19's quadrature along the compact model's own gamma (Eqs. 13 and 18): the data Eq. 20 is
// fitted against.
#include <sstream>

#include "roughsphere/fitting/fit.hpp"
#include "roughsphere/model/bulk_deformation.hpp"
#include "roughsphere/model/correlations.hpp"
#include "roughsphere/model/invalid_input.hpp"

namespace roughsphere::fitting {

FitTable quadrature_edge_points(const CorrelationCoefficients& c, const QuadratureSweep& sweep) {
  if (sweep.points < 2)
    throw InvalidInput("quadrature.points", "quadrature.points = " + std::to_string(sweep.points) +
                                                " is out of range: it must be >= 2");
  require_in_half_open("quadrature.P0_min", sweep.P0_min, "(dimensionless)", 0.0, 1.0, Open::lower);
  require_in_range("quadrature.P0_max", sweep.P0_max, "(dimensionless)", sweep.P0_min, 1.0);
  FitTable out;
  std::ostringstream source;
  source << "Eq. 19 quadrature, " << sweep.points << " P0' in [" << sweep.P0_min << ", "
         << sweep.P0_max << "], a_L' from Eq. 18 {" << c.eq18[0] << ", " << c.eq18[1] << ", "
         << c.eq18[2] << "} branch point " << c.eq18_branch_point;
  out.source = source.str();
  for (int i = 0; i < sweep.points; ++i) {
    const double p0 =
        sweep.P0_min + (sweep.P0_max - sweep.P0_min) * static_cast<double>(i) / (sweep.points - 1);
    const double a_L = correlation::a_L_ratio_eq18(p0, c.eq18, c.eq18_branch_point);
    const double gamma = correlation::gamma_eq13(p0, a_L);
    const QuadratureResult w = bulk_deformation_ratio_eq19(1.0, gamma);  // throws outside [0, 50]
    if (!w.converged)
      throw InvalidInput("gamma", "Eq. 19's quadrature did not converge at gamma = " +
                                      std::to_string(gamma));
    FitPoint p;
    p.P0_ratio = p0;
    p.omega_b_edge_ratio = w.value;
    p.set = "eq19-quadrature";
    out.points.push_back(p);
  }
  return out;
}

}  // namespace roughsphere::fitting
