#pragma once
// The paper's claims, measured by this project: one row per claim, with what the paper says,
// what was measured, where it holds and where it fails (issue 15; the findings that
// tests/model/test_full_paper_claims.cpp asserts, computed here on the report's own inputs).
#include <string>
#include <vector>

#include "roughsphere/datasets/sweep_table.hpp"
#include "roughsphere/model/correlations.hpp"
#include "roughsphere/reports/comparison.hpp"

namespace roughsphere::reports {

struct PaperClaim {
  std::string claim;     ///< the paper's statement, shortened
  std::string measured;  ///< the number this project measures for it
  std::string holds;     ///< where it holds
  std::string fails;     ///< where it fails ("nowhere measured" if it does not)
};

/// The 4.5 % bound the paper states for Eqs. 17-18 against its full model.
inline constexpr double paper_correlation_bound = 0.045;
/// The paper's largest difference of Eq. 20 from Eq. 19 (about 4.6 %).
inline constexpr double paper_eq20_bound = 0.046;

/// Eq. 20 against Eq. 19's quadrature along Eqs. 13 and 18 (0.01 <= P0' <= 1).
PaperClaim eq20_claim(const CorrelationCoefficients& coefficients);

/// Eqs. 17-18 (and, beside them, the extended model) against the full model on every converged
/// case of the sweep with 0.01 <= P0' <= 1; and the E'/H_mic effect on the full model's P0'.
/// Throws std::runtime_error if the sweep lacks a needed column.
std::vector<PaperClaim> sweep_claims(const datasets::SweepTable& sweep, const CorrelationCoefficients& coefficients);

/// The compact model against the data: the pooled RMS beside the paper's 6.2 % and 7.7 %,
/// measured and synthetic apart (a synthetic pool says so).
std::vector<PaperClaim> data_claims(const std::vector<Comparison>& comparisons);

}  // namespace roughsphere::reports
