#pragma once
// Gate kind "validation" (issue 14, docs/gates.md): an opt-in [[gate]] row with
// kind = "validation", model, quantity, set and optionally min_fraction_within. It fails when the
// V&V 20 validation establishes a model error (|mean E| > 2 u_val), when it cannot decide because
// an input's uncertainty is unknown (u_val is then only a lower bound), or when fewer than
// min_fraction_within of the points have |E| <= 2 u_val.
#include <optional>
#include <string>
#include <vector>

#include "roughsphere/reports/comparison.hpp"

namespace roughsphere::reports {

struct GateOutcome;
struct AllowMissing;
struct ValidationRow;

struct ValidationGateRow {
  std::string model = "compact";
  Quantity quantity = Quantity::contact_radius;
  /// A set name, "all-measured", "all-synthetic", "all" (both pools) or "*" (every set).
  std::string set;
  std::optional<double> min_fraction_within;  ///< in [0, 1]
  std::string origin;  ///< the gates file
};

/// Adds `row` to `rows`, replacing a row with the same model, quantity and set.
void add_or_replace(std::vector<ValidationGateRow>& rows, const ValidationGateRow& row);

/// One outcome per gated set (kind "validation"; measured_rms holds |mean E| and limit 2 u_val,
/// both relative; the note says the interval, the parts of u_val, the verdict and the fraction).
std::vector<GateOutcome> evaluate_validation_gates(const std::vector<ValidationGateRow>& gates,
                                                   const std::vector<ValidationRow>& rows,
                                                   const AllowMissing& allow);

}  // namespace roughsphere::reports
