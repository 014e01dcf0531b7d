// read_datasets(path): the sets of a data-set file with their metadata (datasets library), and
// fit(...): a refit of the compact model's correlations (fitting library) with estimates,
// standard errors, covariance and the Ceres summary.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "datasets_summary.hpp"
#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/store.hpp"
#include "roughsphere/fitting/fit.hpp"
#include "roughsphere/model/invalid_input.hpp"

namespace roughsphere::python {
namespace {
using namespace pybind11::literals;

py::object optional_value(const std::optional<double>& v) { return v ? py::object(py::float_(*v)) : py::none(); }

py::array_t<double> array_of(const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); }

// A data set as `datasets show --json` prints it (cli/datasets_summary.cpp: the same writer), SI
// units, with "points" as one NumPy array per column (load_N, a_H_m, alpha, tau, and the measured
// quantities and uncertainties the set has) instead of a list of objects.
py::dict set_to_dict(const datasets::DataSet& s, const std::string& path) {
  nlohmann::json j = cli::set_details_json(s, path);
  const nlohmann::json points = std::move(j["points"]);
  j.erase("points");
  py::dict out = py::module_::import("json").attr("loads")(j.dump());
  std::map<std::string, std::vector<double>> columns;
  std::vector<std::string> order;  // the keys in the writer's order
  for (const nlohmann::json& p : points)
    for (const auto& [key, value] : p.items()) {
      if (!columns.count(key)) order.push_back(key);
      columns[key].push_back(value.get<double>());
    }
  py::dict arrays;
  for (const std::string& key : order) arrays[key.c_str()] = array_of(columns[key]);
  out["points"] = arrays;
  return out;
}

py::list read_datasets(const std::string& path) {
  datasets::DataFile file;
  try {
    file = datasets::read_data_file(path);
  } catch (const datasets::DataError& e) {
    throw py::value_error(e.what());
  }
  py::list sets;
  try {
    for (const datasets::DataSet& s : file.sets) sets.append(set_to_dict(s, path));
  } catch (const InvalidInput& e) {  // a set the model refuses (its alpha and tau are computed)
    throw py::value_error(path + ": " + e.what());
  }
  return sets;
}

// One column of the fit table: None, a scalar for every point, or one value per point; NaN in
// an array marks a point without that quantity.
std::vector<std::optional<double>> column(const py::object& v, std::size_t n, const char* name) {
  std::vector<std::optional<double>> out(n);
  if (v.is_none()) return out;
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(v);
  if (!a || (a.size() != 1 && static_cast<std::size_t>(a.size()) != n))
    throw py::value_error(std::string(name) + ": give one number per point (" + std::to_string(n) + ") or one for all");
  for (std::size_t i = 0; i < n; ++i) {
    const double x = a.data()[a.size() == 1 ? 0 : i];
    if (!std::isnan(x)) out[i] = x;
  }
  return out;
}

py::dict fit_to_dict(const fitting::FitResult& r) {
  py::dict estimates, errors, roles;
  std::vector<std::string> fitted;
  std::vector<double> fitted_errors;
  for (const fitting::CoefficientEstimate& c : r.coefficients) {
    estimates[c.name.c_str()] = c.value;
    errors[c.name.c_str()] = optional_value(c.standard_error);
    roles[c.name.c_str()] = fitting::to_string(c.role);
    if (c.role == fitting::CoefficientRole::fitted) {
      fitted.push_back(c.name);
      fitted_errors.push_back(c.standard_error.value_or(std::nan("")));
    }
  }
  // Covariance of the fitted coefficients from their correlations and standard errors:
  // C_ij = R_ij s_i s_j (both scaled by the reduced chi-square in the fitting library).
  const std::size_t k = fitted.size();
  py::array_t<double> covariance({k, k});
  auto c = covariance.mutable_unchecked<2>();
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = 0; j < k; ++j)
      c(i, j) = r.covariance_available && i < r.correlation_matrix.size() && j < r.correlation_matrix[i].size()
                    ? r.correlation_matrix[i][j] * fitted_errors[i] * fitted_errors[j]
                    : std::nan("");
  py::dict summary("status"_a = std::string(to_string(r.report.status)), "message"_a = r.report.message,
                   "termination"_a = r.termination, "iterations"_a = r.iterations,
                   "initial_cost"_a = r.initial_cost, "final_cost"_a = r.final_cost,
                   "residual_count"_a = r.residual_count, "parameter_count"_a = r.parameter_count,
                   "point_count"_a = r.point_count, "reduced_chi_square"_a = r.reduced_chi_square,
                   "weighted"_a = r.weighted, "covariance_available"_a = r.covariance_available,
                   "covariance_message"_a = r.covariance_message);
  return py::dict("correlation"_a = fitting::to_string(r.correlation), "description"_a = r.description,
                  "estimates"_a = estimates, "standard_errors"_a = errors, "roles"_a = roles,
                  "fitted"_a = fitted, "covariance"_a = covariance, "summary"_a = summary);
}

py::list fit(const py::object& alpha, const py::object& tau, const py::object& P0_ratio,
             const py::object& a_L_ratio, const py::object& omega_b_edge_ratio, const py::object& kappa_ratio,
             const py::object& rel_uncertainty, const std::string& correlation, const std::string& loss,
             int max_iterations) {
  fitting::FitOptions options;
  fitting::FitTable table;
  try {
    options.correlation = fitting::parse_correlation_kind(correlation);
    options.loss = fitting::parse_loss_kind(loss);
    options.max_iterations = max_iterations;
    std::size_t n = 0;  // the longest column; a scalar applies to every point
    for (const py::object* v : {&alpha, &tau, &P0_ratio, &a_L_ratio, &omega_b_edge_ratio, &kappa_ratio})
      if (!v->is_none()) n = std::max(n, static_cast<std::size_t>(py::array(*v).size()));
    const auto a = column(alpha, n, "alpha"), t = column(tau, n, "tau"), p = column(P0_ratio, n, "P0_ratio"),
               l = column(a_L_ratio, n, "a_L_ratio"), w = column(omega_b_edge_ratio, n, "omega_b_edge_ratio"),
               k = column(kappa_ratio, n, "kappa_ratio"), u = column(rel_uncertainty, n, "rel_uncertainty");
    table.source = "python";
    for (std::size_t i = 0; i < n; ++i) {
      fitting::FitPoint point;
      point.alpha = a[i];
      point.tau = t[i];
      point.P0_ratio = p[i];
      point.a_L_ratio = l[i];
      point.omega_b_edge_ratio = w[i];
      point.kappa_ratio = k[i];
      point.rel_uncertainty = u[i];
      table.points.push_back(point);
    }
  } catch (const InvalidInput& e) {
    throw py::value_error(e.what());
  }
  fitting::FitReport report;
  std::optional<std::string> invalid;
  {
    py::gil_scoped_release release;
    try {
      report = fitting::fit_correlations(table, options);
    } catch (const InvalidInput& e) {
      invalid = e.what();
    }
  }
  if (invalid) throw py::value_error(*invalid);
  py::list fits;
  for (const fitting::FitResult& r : report.fits) fits.append(fit_to_dict(r));
  return fits;
}

}  // namespace

void register_datasets(py::module_& m) {
  m.def("read_datasets", &read_datasets, "path"_a,
        "The data sets of a roughsphere data-set file (HDF5): a list of dicts with the keys of "
        "`roughsphere datasets show --json` (metadata, provenance `import`, `input_uncertainty`), SI units, "
        "and `points` a dict of NumPy arrays (load_N, a_H_m, alpha, tau and the measured columns). "
        "ValueError names a bad file.");
}

void register_fit(py::module_& m) {
  m.def("fit", &fit, "alpha"_a = py::none(), "tau"_a = py::none(), "P0_ratio"_a = py::none(),
        "a_L_ratio"_a = py::none(), "omega_b_edge_ratio"_a = py::none(), "kappa_ratio"_a = py::none(),
        "rel_uncertainty"_a = py::none(), py::kw_only(), "correlation"_a = "eq17", "loss"_a = "none",
        "max_iterations"_a = 200,
        "Refits the compact model's correlations (eq17, eq18, eq20, alt, all) to points in the paper's "
        "groups (arrays, NaN where a point lacks a quantity). Returns one dict per fit: estimates, "
        "standard_errors, covariance (of the fitted coefficients, in `fitted` order) and the Ceres summary.");
}

}  // namespace roughsphere::python
