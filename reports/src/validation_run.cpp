#include "roughsphere/reports/validation_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "roughsphere/validation/set_contact.hpp"
#include "roughsphere/validation/validation_statistics.hpp"

namespace roughsphere::reports {
namespace {

Comparison comparison_of(const validation::ModelComparison& m) {
  Comparison c;
  c.set = m.set;
  c.model = m.model;
  c.quantity = m.quantity;
  c.synthetic = m.synthetic;
  for (const validation::PointComparison& p : m.points) {
    c.alpha.push_back(p.alpha);
    c.tau.push_back(p.tau);
    c.load_N.push_back(p.load_N);
    c.measured.push_back(p.D_m);
    c.uncertainty.push_back(p.u_D_m);
    c.predicted.push_back(p.S_m);
    c.hertz_scale.push_back(p.hertz_m);
    c.solved.push_back(p.solved);
    c.unsolved_reason.push_back(p.unsolved_reason);
  }
  compute_statistics(c);
  return c;
}

}  // namespace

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
  for (const validation::PointGroups& g : validation::point_groups(set)) {
    s.alpha_min = std::min(s.alpha_min, g.alpha);
    s.alpha_max = std::max(s.alpha_max, g.alpha);
    s.tau_min = std::min(s.tau_min, g.tau);
    s.tau_max = std::max(s.tau_max, g.tau);
  }
  return s;
}

ValidationRun run_validation(const std::vector<datasets::DataSet>& sets, const ValidationOptions& options) {
  ValidationRun run;
  std::vector<std::string> model_names;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const datasets::DataSet& set = sets[k];
    if (options.progress)
      options.progress("set " + std::to_string(k + 1) + " of " + std::to_string(sets.size()) + ": " + set.name);
    for (validation::ModelComparison& m : validation::compare_set(set, options)) {
      if (std::find(model_names.begin(), model_names.end(), m.model) == model_names.end())
        model_names.push_back(m.model);
      run.comparisons.push_back(comparison_of(m));
      run.validation.push_back(validation_row(std::move(m)));
    }
  }
  // Pooled rows, measured and synthetic apart: one per kind, model and quantity that has sets.
  const std::vector<Comparison> per_set(run.comparisons.begin(), run.comparisons.end());
  const std::vector<ValidationRow> per_set_validation(run.validation.begin(), run.validation.end());
  for (bool synthetic : {false, true})
    for (const std::string& m : model_names)
      for (Quantity q : {Quantity::contact_radius, Quantity::compliance}) {
        const bool any = std::any_of(per_set.begin(), per_set.end(), [&](const Comparison& c) {
          return c.model == m && c.quantity == q && c.synthetic == synthetic;
        });
        if (!any) continue;
        run.comparisons.push_back(pool(per_set, m, q, synthetic));
        run.validation.push_back(pool_validation(per_set_validation, m, q, synthetic));
      }
  return run;
}

std::vector<Comparison> compare_models(const std::vector<datasets::DataSet>& sets,
                                       const ValidationOptions& options) {
  return run_validation(sets, options).comparisons;
}

}  // namespace roughsphere::reports
