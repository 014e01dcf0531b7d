#pragma once
// `roughsphere report`: every data set through every model, the gates, the envelope, the speed
// table and the figures, written into one folder.
#include <functional>
#include <stdexcept>
#include <optional>
#include <string>
#include <vector>

#include "roughsphere/model/correlations.hpp"
#include "roughsphere/reports/gates.hpp"
#include "roughsphere/reports/html.hpp"
#include "roughsphere/reports/report_data.hpp"

namespace roughsphere::reports {

struct ReportRequest {
  std::vector<std::string> data_files;  ///< data-set HDF5 files
  std::optional<std::string> sweep_file;  ///< full-model sweep for the envelope (optional)
  CorrelationCoefficients coefficients{};
  std::string coefficients_label = "paper defaults (Bahrami et al. 2005)";
  std::optional<std::string> baseline_file;  ///< an earlier summary.json
  /// The shipped gates (datasets/data/gates.toml): applied to the shipped sets that are in the
  /// run (a set is shipped when its file lies in shipped_data_dir); its pooled rows apply when any
  /// shipped set is in the run. Rows for shipped sets not in the run are dropped.
  std::optional<std::string> shipped_gates_file;
  std::optional<std::string> shipped_data_dir;
  std::optional<std::string> gates_file;     ///< the user's TOML rows, merged onto the shipped ones
  AllowMissing allow_missing;                ///< `--allow-missing SET[/QUANTITY]`
  std::string generator = "roughsphere";
  bool speed = true;  ///< time the models for the speed-against-error table
  /// Propagate the sets' input uncertainties and estimate the full model's u_num (validation section).
  bool uncertainties = true;
  std::function<void(const std::string&)> progress;
};

/// Bad input (unreadable file, bad gates or baseline): message names the file.
class ReportInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Report {
  ReportData data;
  std::vector<Figure> figures;
};

/// Computes everything; throws ReportInputError on bad input files.
Report build_report(const ReportRequest& request);

/// Writes index.html, summary.json, summary.md, gates.junit.xml, predictions.csv and (with a
/// sweep) envelope.csv
/// into `out_dir`: first into a
/// fresh temporary folder beside it, then swapped into place, so an interrupted run leaves any
/// earlier report whole. An existing non-empty `out_dir` is replaced only with `force`.
void write_report(const Report& report, const std::string& out_dir, bool force);

}  // namespace roughsphere::reports
