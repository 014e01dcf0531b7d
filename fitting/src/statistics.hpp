#pragma once
// Internal: residual statistics per quantity (unweighted relative differences, R^2).
#include <vector>

#include "residual_terms.hpp"
#include "roughsphere/fitting/fit_result.hpp"

namespace roughsphere::fitting::detail {

/// One entry per quantity present in `terms`, from the predictions before (paper's
/// coefficients) and after the fit.
std::vector<QuantityStatistics> quantity_statistics(const std::vector<ResidualTerm>& terms,
                                                    const std::vector<double>& before,
                                                    const std::vector<double>& after);

/// Median absolute deviation from the median, times 1.4826 (a robust standard deviation).
double robust_sigma(std::vector<double> values);

}  // namespace roughsphere::fitting::detail
