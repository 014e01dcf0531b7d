#pragma once
// The report's validation section (issue 14, ASME V&V 20): per set and pooled (measured and
// synthetic apart), per model and quantity, the mean comparison error E relative to the data,
// u_D, u_input, u_num and u_val of the mean, the interval delta_model in E +- 2 u_val, the
// fraction of points with |E| <= 2 u_val and the verdict; a table ranking the inputs by their
// part of u_input. The statistics are the validation library's (validation_statistics.hpp).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "roughsphere/validation/point_comparison.hpp"
#include "roughsphere/validation/validation_statistics.hpp"

namespace roughsphere::reports {

struct ValidationRow {
  std::string set;  ///< a set's name, or "all-measured" / "all-synthetic"
  std::string model;
  validation::Quantity quantity = validation::Quantity::contact_radius;
  bool synthetic = false;
  std::vector<validation::PointComparison> points;  ///< the set's points (empty for a pooled row)
  validation::ValidationStatistics stats;
};

/// The row of one set's comparison (its statistics computed).
ValidationRow validation_row(validation::ModelComparison comparison);

/// The pooled row of every per-set row of one model and quantity whose sets are synthetic (or,
/// with synthetic = false, measured), named pooled_name(synthetic).
ValidationRow pool_validation(const std::vector<ValidationRow>& rows, const std::string& model,
                              validation::Quantity quantity, bool synthetic);

/// The row of `set`, `model` and `quantity` (nullptr when there is none).
const ValidationRow* find_validation_row(const std::vector<ValidationRow>& rows, const std::string& set,
                                         const std::string& model, validation::Quantity quantity);

/// summary.json's "validation" array: per row its statistics and, per point, E, u_D, u_input,
/// u_num and u_val relative to D (null where unknown).
nlohmann::json validation_json(const std::vector<ValidationRow>& rows);
/// summary.md's sections "Validation against uncertainty" and "What dominates u_input".
std::string validation_markdown(const std::vector<ValidationRow>& rows);
/// index.html's section (the same table).
std::string validation_html(const std::vector<ValidationRow>& rows);
/// validation.csv: every point of every set's row, relative to D.
std::string validation_csv(const std::vector<ValidationRow>& rows);

}  // namespace roughsphere::reports
