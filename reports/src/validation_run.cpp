#include "roughsphere/reports/validation_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "roughsphere/model/extended.hpp"
#include "roughsphere/model/hertz.hpp"
#include "roughsphere/model/invalid_input.hpp"

namespace roughsphere::reports {
namespace {

/// What one model predicts at one load: a_L and kappa in SI, or usable = false.
struct Prediction {
  bool usable = false;
  double a_L_m = 0.0, kappa_m = 0.0;
  Status status = Status::converged;  ///< why not usable, for the report's failure counts
};

using Predictor = std::function<Prediction(const ContactParameters&)>;

Prediction from_full(const FullModelResult& r) {
  return {r.report.usable(), r.a_L_m, r.kappa_m, r.report.status};
}

/// The models a set can be run through, by name.
std::vector<std::pair<std::string, Predictor>> models_for(const datasets::DataSet& set,
                                                          const ValidationOptions& o) {
  std::vector<std::pair<std::string, Predictor>> models;
  models.emplace_back("hertz", [](const ContactParameters& c) {
    const HertzResult h = hertz(c);
    return Prediction{true, h.a_H_m, h.kappa_H_m};
  });
  CompactOptions compact;
  compact.coefficients = o.coefficients;
  models.emplace_back("compact", [compact](const ContactParameters& c) {
    const CompactResult r = compact_model(c, compact);
    return Prediction{r.report.usable(), r.a_L_m, r.kappa_m, r.report.status};
  });
  if (const auto hardness = hardness_of(set)) {
    // The extended model (docs/extended-model.md) needs the plastic law's hardness, as full does.
    models.emplace_back("extended", [hardness = *hardness](const ContactParameters& c) {
      try {
        const ExtendedResult r = extended_model(c, hardness);
        return Prediction{r.report.usable(), r.a_L_m, r.kappa_m};
      } catch (const InvalidInput&) {
        return Prediction{};  // outside the inputs it takes (e.g. c1/E'): not solved, as full's failures
      }
    });
    const FullModelOptions full = o.full;
    models.emplace_back("full", [hardness = *hardness, full](const ContactParameters& c) {
      return from_full(solve_plastic(c, hardness, full));
    });
  }
  if (set.mu) {
    GreenwoodTrippParameters summits;
    summits.mu = *set.mu;
    const FullModelOptions full = o.full;
    models.emplace_back("gt", [summits, full](const ContactParameters& c) {
      return from_full(solve_greenwood_tripp(c, summits, full));
    });
  }
  return models;
}

}  // namespace

std::optional<MicrohardnessParameters> hardness_of(const datasets::DataSet& set) {
  if (set.c1_Pa && set.c2) return MicrohardnessParameters{*set.c1_Pa, *set.c2};
  if (set.H_mic_Pa) return MicrohardnessParameters::constant(*set.H_mic_Pa);
  return std::nullopt;
}

ContactParameters contact_of(const datasets::DataSet& set, double load_N) {
  ContactParameters c;
  c.rho_m = set.rho_m;
  // A set may give E' directly (then it is the one used, also when E1, nu1, E2, nu2 are given).
  c.Eprime_Pa = set.Eprime_Pa ? *set.Eprime_Pa
                              : effective_modulus_Pa({set.E1_Pa, set.nu1}, {set.E2_Pa, set.nu2});
  c.sigma_m = set.sigma_m;
  c.slope = set.slope;
  c.load_N = load_N;
  return c;
}

SetInfo describe_set(const datasets::DataSet& set, const std::string& file) {
  SetInfo s;
  s.name = set.name;
  s.title = set.title;
  s.source = set.source;
  s.file = file;
  s.synthetic = set.synthetic;
  s.points = set.size();
  s.has_contact_radius = set.has_contact_radius();
  s.has_compliance = set.has_compliance();
  s.has_greenwood_tripp = set.mu.has_value();
  s.alpha_min = s.tau_min = std::numeric_limits<double>::infinity();
  s.alpha_max = s.tau_max = 0.0;
  for (double F : set.load_N) {
    const ContactParameters c = contact_of(set, F);
    const DimensionlessGroups g = groups_of(c, hertz(c));
    s.alpha_min = std::min(s.alpha_min, g.alpha);
    s.alpha_max = std::max(s.alpha_max, g.alpha);
    s.tau_min = std::min(s.tau_min, g.tau);
    s.tau_max = std::max(s.tau_max, g.tau);
  }
  return s;
}

std::vector<Comparison> compare_models(const std::vector<datasets::DataSet>& sets,
                                       const ValidationOptions& options) {
  std::vector<Comparison> rows;
  std::vector<std::string> model_names;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const datasets::DataSet& set = sets[k];
    if (options.progress)
      options.progress("set " + std::to_string(k + 1) + " of " + std::to_string(sets.size()) + ": " + set.name);
    for (const auto& [name, predict] : models_for(set, options)) {
      if (std::find(model_names.begin(), model_names.end(), name) == model_names.end())
        model_names.push_back(name);
      Comparison radius, compliance;
      for (Comparison* c : {&radius, &compliance}) {
        c->set = set.name;
        c->model = name;
        c->synthetic = set.synthetic;
      }
      radius.quantity = Quantity::contact_radius;
      compliance.quantity = Quantity::compliance;
      for (std::size_t i = 0; i < set.size(); ++i) {
        const ContactParameters contact = contact_of(set, set.load_N[i]);
        const HertzResult h = hertz(contact);
        const DimensionlessGroups g = groups_of(contact, h);
        const Prediction p = predict(contact);
        auto add = [&](Comparison& c, const std::vector<double>& measured,
                       const std::vector<double>& uncertainty, double predicted, double scale) {
          if (measured.empty()) return;
          c.alpha.push_back(g.alpha);
          c.tau.push_back(g.tau);
          c.load_N.push_back(set.load_N[i]);
          c.measured.push_back(measured[i]);
          c.uncertainty.push_back(uncertainty.empty() ? 0.0 : uncertainty[i]);
          c.predicted.push_back(p.usable ? predicted : std::numeric_limits<double>::quiet_NaN());
          c.hertz_scale.push_back(scale);
          c.solved.push_back(p.usable && std::isfinite(predicted));
          c.unsolved_reason.push_back(c.solved.back() ? ""
                                      : p.usable        ? "not_finite"
                                                        : std::string(to_string(p.status)));
        };
        add(radius, set.contact_radius_m, set.contact_radius_uncertainty_m, p.a_L_m, h.a_H_m);
        add(compliance, set.compliance_m, set.compliance_uncertainty_m, p.kappa_m, h.kappa_H_m);
      }
      for (Comparison* c : {&radius, &compliance})
        if (!c->measured.empty()) {
          compute_statistics(*c);
          rows.push_back(std::move(*c));
        }
    }
  }
  // Pooled rows, measured and synthetic apart: one per kind, model and quantity that has sets.
  const std::vector<Comparison> per_set(rows.begin(), rows.end());
  for (bool synthetic : {false, true})
    for (const std::string& m : model_names)
      for (Quantity q : {Quantity::contact_radius, Quantity::compliance}) {
        const bool any = std::any_of(per_set.begin(), per_set.end(), [&](const Comparison& c) {
          return c.model == m && c.quantity == q && c.synthetic == synthetic;
        });
        if (any) rows.push_back(pool(per_set, m, q, synthetic));
      }
  return rows;
}

}  // namespace roughsphere::reports
