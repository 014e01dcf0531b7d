#include "fit_report_output.hpp"

#include <fmt/format.h>

#include <cmath>

namespace roughsphere::cli {
namespace {

using namespace fitting;

nlohmann::json optional_number(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json point_json(const FitPoint& p) {
  nlohmann::json j = nlohmann::json::object();
  if (!p.set.empty()) j["set"] = p.set;
  auto put = [&](const char* key, const std::optional<double>& v) {
    if (v) j[key] = *v;
  };
  put("alpha", p.alpha);
  put("tau", p.tau);
  put("P0_ratio", p.P0_ratio);
  put("a_L_ratio", p.a_L_ratio);
  put("omega_b_edge_ratio", p.omega_b_edge_ratio);
  put("kappa_ratio", p.kappa_ratio);
  return j;
}

nlohmann::json side(double rms, double max_abs, int worst, const FitPoint& point,
                    const std::optional<double>& r2) {
  return {{"rms_rel", rms}, {"max_rel", max_abs}, {"worst_point", worst},
          {"worst", point_json(point)}, {"r_squared", optional_number(r2)}};
}

/// "point 17 (set KYH, alpha 0.5, tau 300, P0' 0.61)"
std::string describe(int index, const FitPoint& p) {
  std::string s = fmt::format("point {}", index);
  std::string inner;
  auto add = [&](const std::string& part) { inner += (inner.empty() ? "" : ", ") + part; };
  if (!p.set.empty()) add("set " + p.set);
  if (p.alpha) add(fmt::format("alpha {:.4g}", *p.alpha));
  if (p.tau) add(fmt::format("tau {:.4g}", *p.tau));
  if (p.P0_ratio) add(fmt::format("P0' {:.4g}", *p.P0_ratio));
  return inner.empty() ? s : s + " (" + inner + ")";
}

std::string fmt_optional(const std::optional<double>& v, const char* spec = "{:.4g}") {
  return v ? fmt::format(fmt::runtime(spec), *v) : std::string("n/a");
}

/// "per_point" or "none" per quantity with residuals; the same merged over every fit.
void add_weights(nlohmann::json& out, const FitResult& r) {
  for (std::size_t q = 0; q < r.weighted_by_quantity.size(); ++q)
    if (const auto& w = r.weighted_by_quantity[q])
      out[to_string(static_cast<Quantity>(q))] = *w ? "per_point" : "none";
}

}  // namespace

const char* standard_errors_note_for(const FitReport& r) {
  for (const FitResult& f : r.fits)
    if (f.absolute_sigma) return absolute_standard_errors_note;
  return standard_errors_note;
}

namespace {
std::vector<nlohmann::json> strong_pairs(const FitResult& f) {
  std::vector<std::string> fitted;
  for (const CoefficientEstimate& c : f.coefficients)
    if (c.role == CoefficientRole::fitted) fitted.push_back(c.name);
  std::vector<nlohmann::json> out;
  const auto& m = f.correlation_matrix;
  for (std::size_t i = 0; i < m.size() && i < fitted.size(); ++i)
    for (std::size_t j = i + 1; j < m[i].size() && j < fitted.size(); ++j)
      if (std::abs(m[i][j]) > strong_correlation)
        out.push_back({{"a", fitted[i]}, {"b", fitted[j]}, {"r", m[i][j]}});
  return out;
}
}  // namespace

std::vector<std::string> strong_correlation_warnings(const FitReport& r) {
  std::vector<std::string> lines;
  for (const FitResult& f : r.fits)
    for (const nlohmann::json& p : strong_pairs(f))
      lines.push_back(fmt::format("{} and {} ({}): r = {:.4f}, |r| > {}: the data determine only a "
                                  "combination of the two; their standard errors are large and "
                                  "not independent",
                                  p["a"].get<std::string>(), p["b"].get<std::string>(), f.description,
                                  p["r"].get<double>(), strong_correlation));
  return lines;
}

nlohmann::json weights_json(const FitReport& r) {
  nlohmann::json w = nlohmann::json::object();
  for (const FitResult& f : r.fits) add_weights(w, f);
  return w;
}

std::string weights_line(const nlohmann::json& weights) {
  std::string s;
  for (const auto& [q, w] : weights.items())
    s += (s.empty() ? "" : ", ") + q + " " +
         (w == "per_point" ? "per-point uncertainty" : "none (unweighted)");
  return "weights: " + (s.empty() ? std::string("none") : s);
}

nlohmann::json fit_status_json(const std::string& correlation, const SolveReport& report,
                               const std::string& termination, int iterations, int points, int residuals) {
  return {{"correlation", correlation}, {"status", std::string(to_string(report.status))},
          {"message", report.message},  {"termination", termination},
          {"iterations", iterations},   {"points", points},
          {"residuals", residuals}};
}

nlohmann::json to_json(const FitResult& r) {
  nlohmann::json j = fit_status_json(fit_name(r), r.report, r.termination, r.iterations,
                                     r.point_count, r.residual_count);
  j["description"] = r.description;
  j["data_source"] = r.data_source;
  j["parameters"] = r.parameter_count;
  j["weighted"] = r.weighted;
  j["weights"] = nlohmann::json::object();
  add_weights(j["weights"], r);
  j["initial_cost"] = r.initial_cost;
  j["final_cost"] = r.final_cost;
  j["reduced_chi_square"] = r.reduced_chi_square;
  j["covariance_available"] = r.covariance_available;
  if (!r.covariance_message.empty()) j["covariance_message"] = r.covariance_message;
  nlohmann::json coefs = nlohmann::json::array();
  std::vector<std::string> fitted;
  for (const CoefficientEstimate& c : r.coefficients) {
    coefs.push_back({{"name", c.name}, {"meaning", c.meaning}, {"role", to_string(c.role)},
                     {"paper", c.paper}, {"start", c.start}, {"value", c.value},
                     {"standard_error", optional_number(c.standard_error)}});
    if (c.role == CoefficientRole::fitted) fitted.push_back(c.name);
  }
  j["coefficients"] = coefs;
  j["correlation_matrix"] = {{"names", fitted}, {"matrix", r.correlation_matrix}};
  j["strong_correlations"] = strong_pairs(r);
  j["usable"] = r.usable();
  j["absolute_sigma"] = r.absolute_sigma;
  nlohmann::json q = nlohmann::json::array();
  for (const QuantityStatistics& s : r.quantities)
    q.push_back({{"quantity", to_string(s.quantity)},
                 {"points", s.points},
                 {"before", side(s.rms_rel_before, s.max_rel_before, s.worst_point_before,
                                 s.worst_before, s.r_squared_before)},
                 {"after", side(s.rms_rel_after, s.max_rel_after, s.worst_point_after,
                                s.worst_after, s.r_squared_after)}});
  j["quantities"] = q;
  if (r.robust) {
    const RobustEffect& e = *r.robust;
    nlohmann::json shift = nlohmann::json::array(), se = nlohmann::json::array();
    for (const auto& v : e.shift_in_standard_errors) shift.push_back(optional_number(v));
    for (const auto& v : e.least_squares_standard_error) se.push_back(optional_number(v));
    j["robust"] = {{"loss", to_string(e.loss)},
                   {"scale", e.scale},
                   {"scale_from_mad", e.scale_from_mad},
                   {"outliers", e.outliers},
                   {"least_squares", e.least_squares},
                   {"least_squares_standard_error", se},
                   {"shift_in_standard_errors", shift}};
  } else {
    j["robust"] = nullptr;
  }
  return j;
}

nlohmann::json to_json(const FitReport& r) {
  nlohmann::json j;
  j["usable"] = r.usable();
  j["standard_errors_note"] = standard_errors_note_for(r);
  j["warnings"] = strong_correlation_warnings(r);
  j["eq18_continuous"] = r.eq18_continuous;
  j["eq20_hertz_limit"] = r.eq20_hertz_limit;
  nlohmann::json fits = nlohmann::json::array();
  for (const FitResult& f : r.fits) fits.push_back(to_json(f));
  j["fits"] = fits;
  j["weights"] = weights_json(r);
  j["coefficients"] = to_json(coefficients_file_for(r))["coefficients"];
  return j;
}

std::string fit_name(const FitResult& fit) {
  if (fit.correlation != CorrelationKind::all) return to_string(fit.correlation);
  // The joint fit of `all`: named by the correlations it fits ("eq17+eq18"), not "all".
  std::string name;
  for (const CoefficientEstimate& c : fit.coefficients) {
    if (c.role == CoefficientRole::held) continue;
    const std::string prefix = c.name.substr(0, c.name.find('['));
    if (("+" + name + "+").find("+" + prefix + "+") == std::string::npos) name += (name.empty() ? "" : "+") + prefix;
  }
  return name.empty() ? std::string(to_string(fit.correlation)) : name;
}

CoefficientsFile coefficients_file_for(const FitReport& r) {
  CoefficientsFile f;
  f.coefficients = r.coefficients;
  nlohmann::json fitted = nlohmann::json::array();
  nlohmann::json not_converged = nlohmann::json::array();
  for (const FitResult& fit : r.fits) {
    if (!fit.usable()) {
      // One object per fit (shape in fitting/README.md): names are strings, the coefficients it
      // would have fitted are listed by name (they keep their start values), counts are numbers.
      nlohmann::json kept = nlohmann::json::array();
      for (const CoefficientEstimate& c : fit.coefficients)
        if (c.role != CoefficientRole::held) kept.push_back(c.name);
      nlohmann::json entry = nlohmann::json::object();
      entry["correlation"] = fit_name(fit);
      entry["description"] = fit.description;
      entry["status"] = std::string(to_string(fit.report.status));
      entry["termination"] = fit.termination;
      entry["iterations"] = fit.iterations;
      entry["message"] = fit.report.usable() ? fit.covariance_message : fit.report.message;
      entry["kept_at_start"] = std::move(kept);
      not_converged.push_back(std::move(entry));
      continue;
    }
    for (const CoefficientEstimate& c : fit.coefficients) {
      if (c.role == CoefficientRole::held) continue;
      fitted.push_back(c.name);
      f.standard_errors[c.name] = optional_number(c.standard_error);
    }
  }
  f.provenance["not_converged"] = not_converged;
  f.provenance["fitted"] = fitted;
  f.provenance["eq18_continuous"] = r.eq18_continuous;
  f.provenance["eq20_hertz_limit"] = r.eq20_hertz_limit;
  f.provenance["standard_errors_note"] = standard_errors_note_for(r);
  return f;
}

std::string to_table(const FitReport& rep) {
  std::string out;
  for (const FitResult& r : rep.fits) {
    out += fmt::format("{}\n", r.description);
    out += fmt::format("  data: {}\n", r.data_source);
    out += fmt::format("  {} points, m = {} residuals ({}), n = {} coefficients\n", r.point_count,
                       r.residual_count,
                       r.weighted ? "relative differences / per-point uncertainty"
                                  : "relative differences, unweighted",
                       r.parameter_count);
    {
      nlohmann::json w = nlohmann::json::object();
      add_weights(w, r);
      out += "  " + weights_line(w) + "\n";
    }
    out += fmt::format("  status {}; Ceres {} after {} iterations; cost {:.4g} -> {:.4g}\n",
                       to_string(r.report.status), r.termination, r.iterations, r.initial_cost,
                       r.final_cost);
    if (!r.report.message.empty()) out += fmt::format("  {}\n", r.report.message);
    out += fmt::format("  reduced chi-square 2*final_cost/(m-n) = {:.4g}\n", r.reduced_chi_square);
    out += fmt::format("  {:<8} {:<8} {:>10} {:>14} {:>11}  {}\n", "coef", "role", "paper",
                       "fitted", "std. error", "meaning");
    for (const CoefficientEstimate& c : r.coefficients)
      out += fmt::format("  {:<8} {:<8} {:>10.6g} {:>14.8g} {:>11}  {}\n", c.name,
                         to_string(c.role), c.paper, c.value, fmt_optional(c.standard_error, "{:.3g}"),
                         c.meaning);
    if (!r.covariance_available) out += fmt::format("  covariance: {}\n", r.covariance_message);
    if (r.correlation_matrix.size() > 1) {
      out += "  correlation matrix:\n";
      for (const auto& row : r.correlation_matrix) {
        out += "   ";
        for (double v : row) out += fmt::format(" {:7.4f}", v);
        out += "\n";
      }
    }
    out += fmt::format("  {:<19} {:>6} {:>21} {:>21} {:>19}\n", "quantity", "points",
                       "RMS rel before/after", "max rel before/after", "R^2 before/after");
    for (const QuantityStatistics& q : r.quantities)
      out += fmt::format("  {:<19} {:>6} {:>9.3f}% {:>9.3f}% {:>9.3f}% {:>9.3f}% {:>9} {:>9}\n",
                         to_string(q.quantity), q.points, 100 * q.rms_rel_before,
                         100 * q.rms_rel_after, 100 * q.max_rel_before, 100 * q.max_rel_after,
                         fmt_optional(q.r_squared_before, "{:.5f}"),
                         fmt_optional(q.r_squared_after, "{:.5f}"));
    for (const QuantityStatistics& q : r.quantities)
      out += fmt::format("  worst {}: before at {}, after at {}\n", to_string(q.quantity),
                         describe(q.worst_point_before, q.worst_before),
                         describe(q.worst_point_after, q.worst_after));
    if (r.robust) {
      const RobustEffect& e = *r.robust;
      out += fmt::format("  robust loss {} with scale {:.4g} ({}); {} residual(s) beyond it\n",
                         to_string(e.loss), e.scale,
                         e.scale_from_mad ? "k * 1.4826 * MAD of the least-squares residuals"
                                          : "given",
                         e.outliers);
      size_t k = 0;
      for (const CoefficientEstimate& c : r.coefficients) {
        if (c.role != CoefficientRole::fitted || k >= e.least_squares.size()) continue;
        out += fmt::format("    {:<8} least squares {:>14.8g} -> robust {:>14.8g} (shift {} "
                           "least-squares std. errors)\n",
                           c.name, e.least_squares[k], c.value,
                           fmt_optional(e.shift_in_standard_errors[k], "{:+.3g}"));
        ++k;
      }
    }
    out += "\n";
  }
  out += fmt::format("({})\n", standard_errors_note_for(rep));
  return out;
}

}  // namespace roughsphere::cli
