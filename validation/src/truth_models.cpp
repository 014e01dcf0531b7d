#include "roughsphere/validation/truth_models.hpp"

#include "roughsphere/model/compact.hpp"
#include "roughsphere/model/full_model.hpp"
#include "roughsphere/model/invalid_input.hpp"
#include "roughsphere/validation/set_contact.hpp"

namespace roughsphere::validation {
namespace {

/// A truth model from any model solve of the set's specimen at one load (the result gives a_L_m,
/// kappa_m and a report).
template <class Solve>
datasets::TruthModel truth_from(Solve solve) {
  return [solve](const datasets::DataSet& set, double load_N) {
    datasets::TruthPoint t;
    try {
      const auto r = solve(set, contact_of(set, load_N));
      t.contact_radius_m = r.a_L_m;
      t.compliance_m = r.kappa_m;
      t.usable = r.report.usable();
      t.message = r.report.message;
    } catch (const InvalidInput& e) {
      t.message = e.what();
    }
    return t;
  };
}

}  // namespace

std::map<std::string, datasets::TruthModel> truth_models() {
  std::map<std::string, datasets::TruthModel> models;
  models["compact"] = truth_from([](const datasets::DataSet&, const ContactParameters& c) {
    return compact_model(c);
  });
  models["full"] = truth_from([](const datasets::DataSet& set, const ContactParameters& c) {
    const auto hardness = hardness_of(set);
    if (!hardness) throw InvalidInput("c1_Pa", "set " + set.name + " gives no microhardness (c1 and c2, or H_mic)");
    return solve_plastic(c, *hardness);
  });
  models["greenwood-tripp"] = truth_from([](const datasets::DataSet& set, const ContactParameters& c) {
    if (!set.mu) throw InvalidInput("mu", "set " + set.name + " gives no Greenwood-Tripp mu");
    GreenwoodTrippParameters g;
    g.mu = *set.mu;
    return solve_greenwood_tripp(c, g);
  });
  return models;
}

}  // namespace roughsphere::validation
