#pragma once
// The validation of a model against a set, or a pool of sets, per ASME V&V 20-2009 (sec. 1-5,
// 2-1): the model error delta_model lies in E +- k u_val (k = 2, about 95 %) for the set's mean
// relative comparison error E = mean_j (S_j - D_j) / D_j, with
//   u_val^2 = u_num^2 + u_input^2 + u_D^2
// taken for the mean: u_input and u_num are fully correlated across a set's points (one set of
// inputs, one grid), so their relative parts average linearly (per input for u_input:
// u_input^2 = sum_k (mean_j e_jk / D_j)^2 with e_jk the first-order effect of input k); the
// readings' u_D are independent, so u_D(mean) = sqrt(sum_j (u_D,j / D_j)^2) / n (= u_D / sqrt(n)
// for a constant relative u_D). Across the sets of a pool everything is independent:
// E_pool = sum_s n_s E_s / N and u_pool^2 = sum_s (n_s / N)^2 u_s^2 (per part).
// Verdict: a model error is established when |E| > 2 u_val; with an unknown u_input (or u_num)
// u_val is a lower bound, so |E| <= 2 u_val still establishes nothing, and |E| > 2 u_val is
// "undetermined".
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "roughsphere/validation/point_comparison.hpp"

namespace roughsphere::validation {

enum class Verdict { no_error_established, error_established, undetermined };
/// "no model error established", "model error established", "undetermined (u_input unknown)".
std::string to_string(Verdict v);

/// One input's part of the set's u_input (relative to D), and its share of u_input^2.
struct InputShare {
  std::string key;
  double u_rel = 0.0;  ///< |mean_j e_jk / D_j| (dimensionless)
  double share = 0.0;  ///< u_rel^2 / u_input^2 (0 when u_input = 0)
};

struct ValidationStatistics {
  std::size_t points = 0;  ///< solved points that entered
  std::size_t failed_points = 0;
  double mean_E = 0.0;  ///< mean relative comparison error (dimensionless)
  double u_D = 0.0;     ///< of the mean, relative
  std::optional<double> u_input, u_num;  ///< of the mean, relative; nullopt: unknown
  std::vector<std::string> unknown_inputs;  ///< why u_input is unknown (metadata keys)
  double u_val = 0.0;   ///< sqrt(u_num^2 + u_input^2 + u_D^2), unknown parts left out
  double low = 0.0, high = 0.0;  ///< mean_E -+ 2 u_val: where delta_model lies
  std::size_t within = 0;        ///< points with |E_j| <= 2 u_val,j (relative to D_j)
  double fraction_within = 0.0;  ///< within / points
  std::vector<InputShare> inputs;  ///< ranked, largest first
  Verdict verdict = Verdict::no_error_established;
  bool complete() const { return u_input.has_value() && u_num.has_value(); }
};

/// Statistics of one model against one set's quantity. No solved point: points = 0, verdict
/// undetermined.
ValidationStatistics validation_statistics(const ModelComparison& c);

/// Pools the statistics of several sets (independent of each other, see above).
ValidationStatistics pool_statistics(const std::vector<ValidationStatistics>& sets);

}  // namespace roughsphere::validation
