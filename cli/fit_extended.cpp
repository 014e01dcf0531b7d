#include "fit_extended.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "coefficients_file.hpp"
#include "exit_codes.hpp"
#include "fit_points_source.hpp"
#include "fit_report_output.hpp"
#include "option_error.hpp"
#include "roughsphere/build_info.hpp"
#include "roughsphere/datasets/metadata.hpp"
#include "roughsphere/fitting/extended_fit.hpp"
#include "roughsphere/model/invalid_input.hpp"

namespace roughsphere::cli {
namespace {

nlohmann::json to_json(const fitting::ExtendedFitReport& r) {
  nlohmann::json j =
      fit_status_json("extended", r.report, r.termination, r.iterations, r.point_count, r.residual_count);
  j["reduced_chi_square"] = r.reduced_chi_square;
  nlohmann::json c = nlohmann::json::array();
  for (size_t i = 0; i < r.names.size(); ++i)
    c.push_back({{"name", r.names[i]},
                 {"value", r.values[i]},
                 {"standard_error", r.standard_errors[i] ? nlohmann::json(*r.standard_errors[i]) : nlohmann::json()}});
  j["coefficients"] = c;
  nlohmann::json q = nlohmann::json::array();
  for (const auto& e : r.quantities)
    q.push_back({{"quantity", fitting::to_string(e.quantity)},
                 {"points", e.points},
                 {"rms_rel_before", e.rms_rel_before},
                 {"max_rel_before", e.max_rel_before},
                 {"rms_rel_after", e.rms_rel_after},
                 {"max_rel_after", e.max_rel_after}});
  j["quantities"] = q;
  if (!r.covariance_message.empty()) j["covariance_message"] = r.covariance_message;
  return j;
}

std::string to_table(const fitting::ExtendedFitReport& r) {
  std::string s = fmt::format("extended model fit: {} ({}, {} iterations), {} points, reduced chi-square {:.4g}\n",
                              to_string(r.report.status), r.termination, r.iterations, r.point_count,
                              r.reduced_chi_square);
  for (size_t i = 0; i < r.names.size(); ++i)
    s += fmt::format("  {:<20} {:>14.8g}  +- {}\n", r.names[i], r.values[i],
                     r.standard_errors[i] ? fmt::format("{:.3g}", *r.standard_errors[i]) : "n/a");
  for (const auto& e : r.quantities)
    s += fmt::format("  {:<12} RMS {:.3f} % max {:.3f} % (start: RMS {:.3f} % max {:.3f} %)\n",
                     fitting::to_string(e.quantity), 100 * e.rms_rel_after, 100 * e.max_rel_after,
                     100 * e.rms_rel_before, 100 * e.max_rel_before);
  return s;
}

}  // namespace

int run_fit_extended(const FitExtendedRequest& q) {
  if (!q.force && std::filesystem::exists(q.out))
    throw OptionError("--out", "'" + q.out + "' exists; not overwritten (use --force to replace it)");
  CoefficientsFile file;
  if (q.start_file) file = read_coefficients_file(*q.start_file);
  const ExtendedCoefficients start = file.extended.value_or(ExtendedCoefficients{});
  const fitting::FitTable table = load_fit_points(q.data, q.sets);
  fitting::ExtendedFitReport report;
  try {
    report = fitting::fit_extended(table, start);
  } catch (const InvalidInput& e) {
    throw OptionError("--data", q.data + ": " + e.what());
  }
  file.extended = report.coefficients;
  for (size_t i = 0; i < report.names.size(); ++i)
    if (report.standard_errors[i]) file.standard_errors[report.names[i]] = *report.standard_errors[i];
  file.provenance["correlation"] = "extended";
  file.provenance["data"] = q.data;
  file.provenance["sets"] = q.sets;
  file.provenance["points"] = report.point_count;
  file.provenance["start"] = q.start_file ? nlohmann::json(*q.start_file) : nlohmann::json("shipped");
  file.provenance["git_commit"] = build_info::git_commit();
  file.provenance["roughsphere_version"] = build_info::version();
  file.provenance["created_utc"] = datasets::utc_now_iso8601();
  file.provenance["standard_errors_note"] =
      "sqrt(diag((J^T J)^-1)) scaled by the reduced chi-square of the relative residuals";
  const bool usable = report.usable();
  if (usable) write_file_atomically(q.out, cli::to_json(file).dump(2) + "\n", q.force);
  if (q.json) {
    nlohmann::json j = to_json(report);
    j["command"] = "fit";
    j["provenance"] = file.provenance;
    j["out"] = q.out;
    j["written"] = usable;
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << to_table(report)
              << (usable ? "coefficients written to " + q.out
                         : "the fit did not converge with a covariance: " + q.out + " not written")
              << '\n';
  }
  return usable ? exit_ok : exit_model_failed;
}

}  // namespace roughsphere::cli
