#include "roughsphere/validation/point_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "roughsphere/model/extended.hpp"
#include "roughsphere/model/grid_convergence.hpp"
#include "roughsphere/model/hertz.hpp"
#include "roughsphere/model/invalid_input.hpp"
#include "roughsphere/validation/input_problem.hpp"
#include "roughsphere/validation/set_contact.hpp"

namespace roughsphere::validation {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// What one model gives at one load: a_L and kappa, and their numerical uncertainty.
struct Prediction {
  bool usable = false;
  double a_L_m = nan, kappa_m = nan;
  std::optional<double> u_num_a_L_m, u_num_kappa_m;
  Status status = Status::outside_validity;  ///< why not usable, for the report's failure counts
};

/// The propagation's model; nullopt for the extended model, which it does not cover (its u_input
/// is then unknown: nothing is invented).
std::optional<uncertainty::Model> model_enum(const std::string& name) {
  if (name == "hertz") return uncertainty::Model::hertz;
  if (name == "compact") return uncertainty::Model::compact;
  if (name == "full") return uncertainty::Model::full;
  if (name == "gt") return uncertainty::Model::gt;
  return std::nullopt;
}

Prediction closed_form(const SolveReport& report, double a_L_m, double kappa_m) {
  // A closed form has no discretisation: its numerical uncertainty is round-off, taken as 0.
  return {report.usable(), a_L_m, kappa_m, 0.0, 0.0, report.status};
}

Prediction numerical(const FullModelResult& r, bool estimate_u_num,
                     const std::function<FullModelGridConvergence()>& convergence) {
  Prediction p{r.report.usable(), r.a_L_m, r.kappa_m, std::nullopt, std::nullopt, r.report.status};
  if (p.usable && estimate_u_num) {
    const FullModelGridConvergence g = convergence();
    if (g.available) {
      p.u_num_a_L_m = g.u_num[uncertainty::a_L_m];
      p.u_num_kappa_m = g.u_num[uncertainty::kappa_m];
    }
  }
  return p;
}

Prediction predict(const datasets::DataSet& set, const std::string& model, const ContactParameters& c,
                   const Options& o) {
  if (model == "hertz") {
    const HertzResult h = hertz(c);
    return closed_form(SolveReport{}, h.a_H_m, h.kappa_H_m);
  }
  if (model == "compact") {
    CompactOptions compact;
    compact.coefficients = o.coefficients;
    const CompactResult r = compact_model(c, compact);
    return closed_form(r.report, r.a_L_m, r.kappa_m);
  }
  if (model == "extended") {
    try {
      const ExtendedResult r = extended_model(c, *hardness_of(set));
      return closed_form(r.report, r.a_L_m, r.kappa_m);
    } catch (const InvalidInput&) {
      return Prediction{};  // outside the inputs it takes (e.g. c1/E'): not solved, as full's failures
    }
  }
  if (model == "full") {
    const MicrohardnessParameters hardness = *hardness_of(set);
    const FullModelResult r = solve_plastic(c, hardness, o.full);
    return numerical(r, o.uncertainties, [&] { return plastic_grid_convergence(c, hardness, o.full, r); });
  }
  GreenwoodTrippParameters summits;
  summits.mu = *set.mu;
  const FullModelResult r = solve_greenwood_tripp(c, summits, o.full);
  return numerical(r, o.uncertainties,
                   [&] { return greenwood_tripp_grid_convergence(c, summits, o.full, r); });
}

/// u_input of a_L and kappa at one load, and each input's signed effect on them.
struct InputPropagation {
  std::optional<double> u_a_L_m, u_kappa_m;
  std::vector<InputEffect> a_L, kappa;
};

InputPropagation propagate_inputs(const datasets::DataSet& set, const std::string& model, double load_N,
                                  const Options& o) {
  InputPropagation out;
  const std::optional<uncertainty::Model> m = model_enum(model);
  if (!m) return out;
  std::optional<uncertainty::Problem> problem = input_problem(set, *m, load_N);
  if (!problem) return out;
  const bool exact = std::all_of(problem->inputs.begin(), problem->inputs.end(),
                                 [](const uncertainty::Input& in) { return in.u == 0.0; });
  if (exact) {  // every input stated exact: nothing to propagate
    out.u_a_L_m = out.u_kappa_m = 0.0;
    return out;
  }
  problem->compact.coefficients = o.coefficients;
  problem->full = o.full;
  try {
    const uncertainty::LinearResult r = uncertainty::propagate_linear(*problem);
    if (!r.nominal.report.usable()) return out;
    out.u_a_L_m = r.u[uncertainty::a_L_m];
    out.u_kappa_m = r.u[uncertainty::kappa_m];
    for (std::size_t i = 0; i < problem->inputs.size(); ++i) {
      const uncertainty::Input& in = problem->inputs[i];
      if (in.u == 0.0) continue;
      out.a_L.push_back({metadata_key(in.name), r.sensitivity[i][uncertainty::a_L_m] * in.u});
      out.kappa.push_back({metadata_key(in.name), r.sensitivity[i][uncertainty::kappa_m] * in.u});
    }
  } catch (const InvalidInput&) {
    // A perturbed input the model refuses: u_input stays unknown for this point.
  }
  for (std::optional<double>* u : {&out.u_a_L_m, &out.u_kappa_m})
    if (*u && !std::isfinite(**u)) u->reset();
  return out;
}

}  // namespace

double PointComparison::u_val_m() const {
  const double ui = u_input_m.value_or(0.0), un = u_num_m.value_or(0.0);
  return std::sqrt(un * un + ui * ui + u_D_m * u_D_m);
}

std::vector<std::string> models_for(const datasets::DataSet& set) {
  std::vector<std::string> models{"hertz", "compact"};
  if (hardness_of(set)) {
    models.emplace_back("extended");  // docs/extended-model.md: the plastic law's hardness, as full
    models.emplace_back("full");
  }
  if (set.mu) models.emplace_back("gt");
  return models;
}

std::vector<ModelComparison> compare_set(const datasets::DataSet& set, const Options& options) {
  std::vector<ModelComparison> out;
  const std::vector<PointGroups> groups = point_groups(set);
  for (const std::string& model : models_for(set)) {
    ModelComparison radius, compliance;
    for (ModelComparison* c : {&radius, &compliance}) {
      c->set = set.name;
      c->model = model;
      c->synthetic = set.synthetic;
      if (const auto m = model_enum(model)) c->unknown_inputs = unknown_input_keys(set, *m);
    }
    radius.quantity = Quantity::contact_radius;
    compliance.quantity = Quantity::compliance;
    for (std::size_t i = 0; i < set.size(); ++i) {
      const double F = set.load_N[i];
      const Prediction p = predict(set, model, contact_of(set, F), options);
      InputPropagation inputs;
      if (options.uncertainties && p.usable) inputs = propagate_inputs(set, model, F, options);
      auto add = [&](ModelComparison& c, const std::vector<double>& measured, const std::vector<double>& u_D,
                     double predicted, double hertz_m, const std::optional<double>& u_num,
                     const std::optional<double>& u_input, const std::vector<InputEffect>& effects) {
        if (measured.empty()) return;
        PointComparison pc;
        pc.load_N = F;
        pc.alpha = groups[i].alpha;
        pc.tau = groups[i].tau;
        pc.hertz_m = hertz_m;
        pc.D_m = measured[i];
        pc.solved = p.usable && std::isfinite(predicted);
        pc.S_m = pc.solved ? predicted : nan;
        pc.unsolved_reason = pc.solved ? "" : p.usable ? "not_finite" : std::string(to_string(p.status));
        pc.u_D_m = u_D.empty() ? 0.0 : u_D[i];
        pc.u_num_m = u_num;
        pc.u_input_m = u_input;
        pc.input_effects = effects;
        c.points.push_back(std::move(pc));
      };
      add(radius, set.contact_radius_m, set.contact_radius_uncertainty_m, p.a_L_m, groups[i].a_H_m,
          p.u_num_a_L_m, inputs.u_a_L_m, inputs.a_L);
      add(compliance, set.compliance_m, set.compliance_uncertainty_m, p.kappa_m, groups[i].kappa_H_m,
          p.u_num_kappa_m, inputs.u_kappa_m, inputs.kappa);
    }
    for (ModelComparison* c : {&radius, &compliance})
      if (!c->points.empty()) out.push_back(std::move(*c));
  }
  return out;
}

}  // namespace roughsphere::validation
