#pragma once
// Accuracy gates: one table of bounds {model, quantity, set} -> max RMS relative difference, each
// loosening of the paper's bound carrying its reason (as Boost.Math keeps its expected errors),
// plus a regression check against a baseline summary.json.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "roughsphere/reports/comparison.hpp"

namespace roughsphere::reports {

/// The paper's RMS differences against experiments: 6.2 % (contact radius), 7.7 % (compliance).
inline constexpr double paper_rms_contact_radius = 0.062;
inline constexpr double paper_rms_compliance = 0.077;
double paper_bound(Quantity q);

struct GateRow {
  std::string model = "compact";
  Quantity quantity = Quantity::contact_radius;
  std::string set = "all";  ///< a set name, "all" (pooled), or "*" (every set, one row each)
  double max_rms = 0.0;     ///< bound on the RMS relative difference (dimensionless)
  std::string reason;       ///< required when max_rms is looser than the paper's bound
  bool known_departure() const { return max_rms > paper_bound(quantity) + 1e-12; }
};

struct BaselineMargin {
  double relative = 0.05;   ///< an RMS may grow by 5 % of its baseline value ...
  double absolute = 0.002;  ///< ... plus 0.2 percentage points, before the regression gate fails
};

struct GateTable {
  std::vector<GateRow> rows;
  BaselineMargin margin;
};

/// The defaults: the compact model, per set ("*") and pooled ("all"), at the paper's bounds.
GateTable default_gates();

/// Reads a TOML gates file and merges its rows onto `base` (a row with the same model, quantity
/// and set replaces the earlier one). Throws std::runtime_error naming the file, line and key on
/// unknown keys, bad values, or a loosened bound without a reason.
GateTable merge_gates_file(const GateTable& base, const std::string& path);

struct GateOutcome {
  std::string kind;  ///< "bound" or "baseline"
  GateRow row;       ///< with set expanded from "*" to the set's name
  double measured_rms = 0.0;
  double limit = 0.0;  ///< the bound, or the baseline's allowance
  std::optional<double> baseline_rms;
  bool passed = false;
  std::size_t points = 0;
  std::string note;  ///< e.g. "no data for this gate"
};

/// key "set/model/quantity" -> RMS, as read from an earlier summary.json.
using BaselineRms = std::map<std::string, double>;
std::string baseline_key(const std::string& set, const std::string& model, Quantity q);
BaselineRms read_baseline(const std::string& summary_json_path);  ///< throws on bad files

/// Evaluates every gate row against the comparisons (both per-set and pooled rows), and, when a
/// baseline is given, adds one regression row per compared key found in both.
std::vector<GateOutcome> evaluate_gates(const GateTable& gates,
                                        const std::vector<Comparison>& comparisons,
                                        const BaselineRms* baseline);

}  // namespace roughsphere::reports
