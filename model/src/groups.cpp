#include "roughsphere/model/groups.hpp"

#include <cmath>

#include "roughsphere/model/invalid_input.hpp"

namespace roughsphere {

double greenwood_tripp_T(const ContactParameters& c) {
  validate(c);
  require_positive("sigma_m", c.sigma_m, "m");
  return 2.0 * c.load_N / (c.sigma_m * c.Eprime_Pa * std::sqrt(2.0 * c.rho_m * c.sigma_m));
}

double greenwood_tripp_mu(double sigma_m, double rho_m, double eta_per_m2, double beta_m) {
  require_positive("sigma_m", sigma_m, "m");
  require_positive("rho_m", rho_m, "m");
  require_positive("eta_per_m2", eta_per_m2, "1/m^2");
  require_positive("beta_m", beta_m, "m");
  return 8.0 / 3.0 * sigma_m * eta_per_m2 * std::sqrt(2.0 * rho_m * beta_m);
}

}  // namespace roughsphere
