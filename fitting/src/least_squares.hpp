#pragma once
// Internal: one Ceres solve over residual terms, and its covariance.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "residual_terms.hpp"
#include "roughsphere/fitting/fit_options.hpp"

namespace roughsphere::fitting::detail {

/// Coefficient values, one vector per block (sizes block_sizes).
using BlockValues = std::array<std::vector<double>, block_count>;
BlockValues block_values(const CorrelationCoefficients& c);
void store_blocks(const BlockValues& v, const BlockSet& which, CorrelationCoefficients& c);

/// A free coefficient: (block, index). Eq. 18's c[1] is not free when continuous.
struct FreeCoefficient {
  int block;
  int index;
};
/// True for a coefficient that a constraint derives from the others of its block: Eq. 18's c[1]
/// when continuous, Eq. 20's c[1] at the Hertz limit.
bool is_derived(int block, int index, const PredictionModel& model);
/// d(derived coefficient) / d(each coefficient of its block).
std::vector<double> derived_gradient(int block, const PredictionModel& model);

std::vector<FreeCoefficient> free_coefficients(const BlockSet& free_blocks,
                                               const PredictionModel& model);

struct LeastSquaresSolution {
  BlockValues values;          ///< at the solution (continuous Eq. 18: c[1] derived)
  bool usable = false;         ///< Ceres's IsSolutionUsable() and termination CONVERGENCE
  std::string termination;     ///< Ceres termination type
  std::string message;         ///< Ceres's message
  int iterations = 0;
  double initial_cost = 0.0, final_cost = 0.0;
  /// Covariance (J^T J)^-1 of the free coefficients for unit-variance residuals, unscaled;
  /// empty when Ceres could not compute it (rank-deficient Jacobian).
  std::vector<std::vector<double>> covariance;
  std::string covariance_message;
};

struct LossSpec {
  LossKind kind = LossKind::none;
  double scale = 1.0;
};

LeastSquaresSolution solve_least_squares(const std::vector<ResidualTerm>& terms,
                                         const PredictionModel& model, const BlockSet& free_blocks,
                                         const BlockValues& start, const LossSpec& loss,
                                         int max_iterations);

/// The weighted residuals of every term at `values` (no loss).
std::vector<double> weighted_residuals(const std::vector<ResidualTerm>& terms,
                                       const PredictionModel& model, const BlockValues& values);

/// The predictions of every term at `values`.
std::vector<double> predictions(const std::vector<ResidualTerm>& terms, const PredictionModel& model,
                                const BlockValues& values);

}  // namespace roughsphere::fitting::detail
