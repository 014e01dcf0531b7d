#include "roughsphere/validation/input_problem.hpp"

#include <algorithm>


namespace roughsphere::validation {
namespace {

using uncertainty::Model;

/// Every input of the problem for `model`: propagation name, metadata key, nominal value (SI).
struct NamedInput {
  const char* name;
  const char* key;
  double value;
};

std::vector<NamedInput> inputs_of(const datasets::DataSet& set, Model model, double load_N) {
  std::vector<NamedInput> in{{"rho", "rho", set.rho_m}};
  if (set.Eprime_Pa)
    in.push_back({"Eprime", "Eprime", *set.Eprime_Pa});
  else
    for (const NamedInput& e : {NamedInput{"E1", "E1", set.E1_Pa}, NamedInput{"nu1", "nu1", set.nu1},
                                NamedInput{"E2", "E2", set.E2_Pa}, NamedInput{"nu2", "nu2", set.nu2}})
      in.push_back(e);
  in.push_back({"sigma", "sigma", set.sigma_m});
  in.push_back({"m", "m", set.slope});
  in.push_back({"F", "load", load_N});
  if (model == Model::full) {
    if (set.c1_Pa && set.c2) {
      in.push_back({"c1", "c1", *set.c1_Pa});
      in.push_back({"c2", "c2", *set.c2});
    } else if (set.H_mic_Pa) {
      in.push_back({"Hmic", "H_mic", *set.H_mic_Pa});
    }
  }
  if (model == Model::gt && set.mu) in.push_back({"mu", "mu", *set.mu});
  return in;
}

/// Whether `model` depends on the input of metadata key `key` (Hertz: not on the roughness;
/// Greenwood-Tripp with mu: not on the slope).
bool used_by(Model model, const std::string& key) {
  if (key == "sigma") return model != Model::hertz;
  if (key == "m") return model == Model::compact || model == Model::full;
  return true;
}

}  // namespace

std::string metadata_key(const std::string& input_name) {
  if (input_name == "F") return "load";
  if (input_name == "Hmic") return "H_mic";
  return input_name;
}

std::vector<std::string> input_keys(const datasets::DataSet& set, Model model) {
  std::vector<std::string> keys;
  for (const NamedInput& in : inputs_of(set, model, 1.0))
    if (used_by(model, in.key)) keys.emplace_back(in.key);
  return keys;
}

std::vector<std::string> unknown_input_keys(const datasets::DataSet& set, Model model) {
  std::vector<std::string> unknown;
  for (const std::string& key : input_keys(set, model))
    if (!set.input_uncertainty || !set.input_uncertainty->count(key)) unknown.push_back(key);
  return unknown;
}

std::optional<uncertainty::Problem> input_problem(const datasets::DataSet& set, Model model, double load_N) {
  if (!unknown_input_keys(set, model).empty()) return std::nullopt;
  uncertainty::Problem p;
  p.model = model;
  for (const NamedInput& in : inputs_of(set, model, load_N)) {
    const auto it = set.input_uncertainty->find(in.key);
    // An input the model does not use may go unstated: it is exact for this model.
    const double u = it == set.input_uncertainty->end() ? 0.0 : it->second.absolute_for(in.value);
    p.inputs.push_back({in.name, in.value, u});
  }
  return p;
}

}  // namespace roughsphere::validation
