// u_num and the input-uncertainty propagation of the Python model calls (uncertainty_bindings.hpp).
// The numbers come from the model library and the objects from the CLI's JSON writers, so the
// Python result has the names and values of `solve --json` by construction.
#include "uncertainty_bindings.hpp"

#include "roughsphere/units/uncertainty_text.hpp"

#include <map>
#include <optional>

#include <pybind11/numpy.h>

#include "roughsphere/model/invalid_input.hpp"
#include "uncertainty_output.hpp"

namespace roughsphere::python {
namespace {

// nlohmann's dump writes the shortest text that reads back as the same double, so json.loads
// gives exactly the CLI's numbers (null for what the CLI prints as null).
py::object to_python(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

// Python argument -> the propagation's input name (the CLI's --u-NAME).
const std::map<std::string, std::string>& propagation_names() {
  static const std::map<std::string, std::string> names{
      {"rho_m", "rho"}, {"Eprime_Pa", "Eprime"}, {"sigma_m", "sigma"}, {"m", "m"},       {"F_N", "F"},
      {"c1_Pa", "c1"},  {"c2", "c2"},           {"H_mic_Pa", "Hmic"}, {"mu", "mu"},     {"eta_per_m2", "eta"},
      {"beta_m", "beta"}};
  return names;
}

std::string python_name_of(const std::string& propagation_name) {
  for (const auto& [python, name] : propagation_names())
    if (name == propagation_name) return python;
  return propagation_name;
}

double scalar(const std::string& name, const py::object& value) {
  if (!(PyFloat_Check(value.ptr()) || PyLong_Check(value.ptr()) ||
        (py::isinstance<py::array>(value) && py::array(value).ndim() == 0)))
    throw py::value_error(name + ": the input-uncertainty propagation (u=) takes scalar inputs; call it per element");
  return value.cast<double>();
}

}  // namespace

py::object grid_convergence_to_python(const FullModelGridConvergence& grid) { return to_python(cli::to_json(grid)); }

py::object propagate_to_python(uncertainty::Model model, const std::vector<std::pair<std::string, py::object>>& inputs,
                               const PropagationRequest& request, const CompactOptions& compact,
                               const FullModelOptions& full) {
  if (request.method != "linear" && request.method != "monte-carlo")
    throw py::value_error("uncertainty: '" + request.method + "' is not linear or monte-carlo");
  // The same bounds as `solve --samples` (cli/uncertainty_options.cpp).
  if (request.samples < 100 || request.samples > 10000000)
    throw py::value_error("samples: " + std::to_string(request.samples) + " is out of range: 100..10000000");
  const py::dict u = request.u;
  std::map<std::string, double> given;
  for (const auto& [key, value] : u) {
    const std::string name = py::str(key);
    if (!propagation_names().count(name))
      throw py::value_error("u: '" + name + "' is not an input name (rho_m, Eprime_Pa, sigma_m, m, F_N, c1_Pa, c2, "
                            "H_mic_Pa, mu, eta_per_m2, beta_m)");
    given[name] = scalar("u['" + name + "']", py::reinterpret_borrow<py::object>(value));
  }
  uncertainty::Problem problem;
  problem.model = model;
  problem.compact = compact;
  problem.full = full;
  problem.full.profiles = false;  // the propagation needs no profiles (as the CLI's)
  for (const auto& [name, value] : inputs) {
    const auto it = given.find(name);
    const double nominal = scalar(name, value);
    if (it != given.end()) {
      // The CLI's rule (units::standard_uncertainty_problem): finite, and below the value itself.
      units::UncertaintyText absolute;
      absolute.value = it->second;
      if (const auto problem_text = units::standard_uncertainty_problem(absolute, nominal))
        throw py::value_error("u['" + name + "'] = " + py::str(py::float_(it->second)).cast<std::string>() + " " +
                              *problem_text);
    }
    problem.inputs.push_back({propagation_names().at(name), nominal, it == given.end() ? 0.0 : it->second});
    if (it != given.end()) given.erase(it);
  }
  if (!given.empty())
    throw py::value_error("u: " + given.begin()->first + " is not an input of this call: give " + given.begin()->first +
                          " or drop it from u");
  cli::PropagationOutcome outcome;
  std::optional<std::string> refused;
  {
    py::gil_scoped_release release;  // Monte Carlo runs the model 10^4 times
    try {
      outcome = cli::propagate(problem, request.method, request.samples, request.seed);
    } catch (const InvalidInput& e) {
      const std::string& p = e.parameter();
      refused = (p == "samples" || p == "inputs" ? p : "u['" + python_name_of(p) + "']") + ": " + e.what();
    }
  }
  if (refused) throw py::value_error(*refused);
  return to_python(cli::to_json(outcome));
}

}  // namespace roughsphere::python
