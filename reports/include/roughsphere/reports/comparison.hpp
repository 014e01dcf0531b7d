#pragma once
// One model's predictions of one measured quantity of one data set, and its error statistics.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace roughsphere::reports {

enum class Quantity { contact_radius, compliance };
std::string to_string(Quantity q);
Quantity quantity_from_string(const std::string& name);  ///< throws std::invalid_argument
/// "contact radius" or "compliance", for text a human reads (plots, captions).
inline const char* display_name(Quantity q) { return q == Quantity::contact_radius ? "contact radius" : "compliance"; }

struct ErrorStatistics {
  std::size_t points = 0;         ///< points that entered the statistics
  std::size_t failed_points = 0;  ///< points the model could not solve (excluded, reported)
  double rms_rel = 0.0;           ///< sqrt(mean(((model - data) / data)^2)) (dimensionless)
  double max_rel = 0.0;           ///< max |model - data| / data (dimensionless)
  double worst_alpha = 0.0;       ///< alpha of the point with max_rel
  double alpha_min = 0.0, alpha_max = 0.0, tau_min = 0.0, tau_max = 0.0;
  /// Why the failed points did not solve: "outside_validity", "not_converged" (the solver's
  /// status, status.hpp), "not_finite" (a usable status with a non-finite value) -> count.
  std::map<std::string, std::size_t> failed_by_reason;
};

/// "2 outside_validity, 1 not_converged" (empty when no point failed).
std::string describe_failures(const ErrorStatistics& s);

struct Comparison {
  std::string set;      ///< data set name, or "all-measured" / "all-synthetic" for the pooled rows
  std::string model;    ///< hertz | compact | full | gt
  Quantity quantity = Quantity::contact_radius;
  bool synthetic = false;  ///< true for a synthetic set (pooled rows never mix the two kinds)
  std::vector<double> alpha, tau, load_N, measured, predicted, uncertainty;  // SI
  std::vector<double> hertz_scale;  ///< a_H or kappa_H at each point, for normalised plots (m)
  std::vector<bool> solved;  ///< false where the model returned no usable result
  /// Per point: "" where solved, else why not (see ErrorStatistics::failed_by_reason). May be
  /// left empty by a caller that does not know; the failed points then count as "unknown".
  std::vector<std::string> unsolved_reason;
  ErrorStatistics stats;
};

/// Fills c.stats from the point vectors. Points with solved == false are counted as failed.
void compute_statistics(Comparison& c);

/// The names of the pooled rows: measured and synthetic points are never pooled together.
inline constexpr const char* pooled_measured = "all-measured";
inline constexpr const char* pooled_synthetic = "all-synthetic";
inline const char* pooled_name(bool synthetic) { return synthetic ? pooled_synthetic : pooled_measured; }
/// True for "all-measured" and "all-synthetic".
bool is_pooled(const std::string& set);
/// "measured" or "synthetic", the word every table row, legend and JUnit case carries.
inline const char* kind_word(bool synthetic) { return synthetic ? "synthetic" : "measured"; }

/// Pools every per-set comparison of one model and quantity whose sets are synthetic (or, with
/// synthetic = false, measured) into a row named pooled_name(synthetic).
Comparison pool(const std::vector<Comparison>& rows, const std::string& model, Quantity q,
                bool synthetic);

}  // namespace roughsphere::reports
