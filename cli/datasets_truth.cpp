#include "datasets_truth.hpp"

#include "roughsphere/model/compact.hpp"
#include "roughsphere/model/invalid_input.hpp"

namespace roughsphere::cli {

ContactParameters contact_of(const datasets::DataSet& set, double load_N) {
  ContactParameters c;
  c.rho_m = set.rho_m;
  c.Eprime_Pa = effective_modulus_Pa({set.E1_Pa, set.nu1}, {set.E2_Pa, set.nu2});
  c.sigma_m = set.sigma_m;
  c.slope = set.slope;
  c.load_N = load_N;
  return c;
}

std::map<std::string, datasets::TruthModel> datasets_truth_models() {
  std::map<std::string, datasets::TruthModel> models;
  models["compact"] = [](const datasets::DataSet& set, double load_N) {
    datasets::TruthPoint t;
    try {
      const CompactResult r = compact_model(contact_of(set, load_N));
      t.contact_radius_m = r.a_L_m;
      t.compliance_m = r.kappa_m;
      t.usable = r.report.usable();
      t.message = r.report.message;
    } catch (const InvalidInput& e) {
      t.message = e.what();
    }
    return t;
  };
  return models;
}

}  // namespace roughsphere::cli
