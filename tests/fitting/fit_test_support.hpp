#pragma once
// Shared inputs of the fitting tests: grids covering the paper's fitting range, and lookups.
#include <string>

#include "roughsphere/fitting/fit_result.hpp"
#include "roughsphere/fitting/synthetic_points.hpp"

namespace roughsphere::test {

/// alpha from 1e-3 to 200 and tau from 10 to 1e4 (log-spaced): with the paper's Eq. 17 this
/// spans P0' from about 0.0035 to 0.999, i.e. both branches of Eq. 18 (branch point 0.47).
inline fitting::SyntheticOptions paper_range_grid(int n_alpha = 14, int n_tau = 5) {
  fitting::SyntheticOptions o;
  o.alpha = fitting::log_spaced(1e-3, 200.0, n_alpha);
  o.tau = fitting::log_spaced(10.0, 1e4, n_tau);
  return o;
}

/// The estimate named `name` ("eq17[0]", ...) in a fit; throws if absent.
inline const fitting::CoefficientEstimate& coefficient(const fitting::FitResult& r,
                                                        const std::string& name) {
  for (const auto& c : r.coefficients)
    if (c.name == name) return c;
  throw std::out_of_range("no coefficient " + name);
}

}  // namespace roughsphere::test
