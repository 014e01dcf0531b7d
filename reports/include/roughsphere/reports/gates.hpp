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
  /// A set name; "all-measured" or "all-synthetic" (a pooled row); "all" (both pooled rows, one
  /// outcome each); or "*" (every set, one row each).
  std::string set = pooled_synthetic;
  double max_rms = 0.0;     ///< bound on the RMS relative difference (dimensionless)
  std::string reason;       ///< required when max_rms is looser than the paper's bound
  std::string origin = "the defaults (the paper's bounds)";  ///< where the row came from: a file's path
  bool known_departure() const { return max_rms > paper_bound(quantity) + 1e-12; }
};

struct BaselineMargin {
  double relative = 0.05;   ///< an RMS may grow by 5 % of its baseline value ...
  double absolute = 0.002;  ///< ... plus 0.2 percentage points, before the regression gate fails
};

struct GateTable {
  std::vector<GateRow> rows;
  BaselineMargin margin;
  std::string margin_origin = "the defaults";  ///< the file whose [baseline] set the margin
};

/// The defaults: the compact model, per set ("*") and pooled ("all": measured and synthetic
/// apart), at the paper's bounds.
GateTable default_gates();

/// Adds `row` to `table`, replacing a row with the same model, quantity and set.
void add_or_replace(GateTable& table, const GateRow& row);

/// Reads a TOML gates file (schema in docs/gates.md) into a table of its own rows (origin = the
/// path) and margin. Throws std::runtime_error naming the file, line and key on unknown keys, bad
/// values, or a loosened bound without a reason.
GateTable read_gates_file(const std::string& path, const BaselineMargin& margin = {});

/// Reads a TOML gates file and merges its rows onto `base` (a row with the same model, quantity
/// and set replaces the earlier one); its [baseline] margins, when given, replace base's.
GateTable merge_gates_file(const GateTable& base, const std::string& path);

struct GateOutcome {
  std::string kind;  ///< "bound" or "baseline"
  GateRow row;       ///< with set expanded from "*" / "all" to the set's name
  std::optional<bool> synthetic;  ///< the kind of data gated (unknown when the set is absent)
  double measured_rms = 0.0;
  double limit = 0.0;  ///< the bound, or the baseline's allowance
  std::optional<double> baseline_rms;
  BaselineMargin margin;  ///< for baseline rows: the margin the limit was computed with
  bool passed = false;
  bool skipped = false;  ///< nothing to gate, and that is allowed (passed is then true)
  std::size_t points = 0;  ///< solved points that entered the RMS
  /// Baseline rows: the baseline's point count and solved count (when its summary.json gives
  /// them) and this run's; fewer now than in the baseline fails the gate.
  std::optional<std::size_t> baseline_points, baseline_solved;
  std::size_t total_points = 0;
  std::string note;  ///< e.g. "no compliance data in this run"
};

/// One line saying what a gate checked and how it came out, for the terminal and JUnit: set and
/// its kind, quantity, model, the new RMS, the limit, and for baseline rows the baseline RMS and
/// the margin; for a failure, where the gate came from.
std::string describe(const GateOutcome& g);

/// One row of an earlier summary.json.
struct BaselineRow {
  double rms_rel = 0.0;
  bool synthetic = true;
  /// For a pooled row: the sets it pooled (the baseline's per-set rows of that model, quantity
  /// and kind). A pooled row is compared only when this run pools the same sets.
  std::vector<std::string> members;
  /// The row's point count (solved + failed) and solved count, when the summary.json gives them
  /// ("points" and "failed_points"; older ones may not).
  std::optional<std::size_t> points, solved;
};
/// key "set/model/quantity" -> the earlier RMS, as read from an earlier summary.json.
using BaselineRms = std::map<std::string, BaselineRow>;
std::string baseline_key(const std::string& set, const std::string& model, Quantity q);
/// Reads an earlier summary.json. A pooled "all" row of an older report is read as
/// "all-synthetic" when every set it lists is synthetic ("all-measured" when every one is
/// measured); a mixed "all" row cannot be compared and is dropped with a line in `notes`.
/// Throws std::runtime_error on a bad file or one with no comparisons at all.
BaselineRms read_baseline(const std::string& summary_json_path, std::vector<std::string>* notes = nullptr);

/// What a run may lack without failing the baseline check: "SET" (every quantity of the set) or
/// "SET/QUANTITY" (`--allow-missing`). Also excuses a gates-file row for a set not in the run.
struct AllowMissing {
  std::vector<std::string> entries;
  bool allows(const std::string& set, Quantity q) const;
};
/// Checks one --allow-missing entry; throws std::invalid_argument naming it when the quantity
/// after '/' is not contact_radius or compliance, or the set part is empty.
void check_allow_missing_entry(const std::string& entry);

/// Evaluates every gate row against the comparisons (per-set and pooled rows). A row for a named
/// set that is not in the run, or lacks the quantity or the model, fails (unless `allow` names
/// it); a pooled row with no data is skipped. When a baseline is given, adds one regression row
/// per baseline key: a key missing from this run fails unless `allow` names it; a pooled key whose
/// sets differ from this run's pool is skipped with a note naming the difference; a row with
/// fewer points, or fewer solved points, than the baseline's fails (naming both counts) unless
/// `allow` names it.
std::vector<GateOutcome> evaluate_gates(const GateTable& gates,
                                        const std::vector<Comparison>& comparisons,
                                        const BaselineRms* baseline, const AllowMissing& allow = {});

}  // namespace roughsphere::reports
