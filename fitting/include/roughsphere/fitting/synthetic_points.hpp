#pragma once
// Points generated from the correlations themselves, exactly or with seeded, portable noise:
// the known-answer inputs of the fitting tests and benchmarks.
#include <cstdint>
#include <random>
#include <vector>

#include "roughsphere/fitting/fit_points.hpp"
#include "roughsphere/model/correlations.hpp"

namespace roughsphere::fitting {

/// Standard normal deviates by Box-Muller on std::mt19937_64. The standard fixes mt19937_64's
/// output sequence, and the transform is written here, so a seed gives the same deviates with
/// every compiler and standard library (std::normal_distribution does not).
class PortableNormal {
 public:
  explicit PortableNormal(std::uint64_t seed) : engine_(seed) {}
  double operator()();

 private:
  double uniform_open_closed();  ///< in (0, 1], from the top 53 bits
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

struct SyntheticOptions {
  std::vector<double> alpha;  ///< grid of alpha (dimensionless); every alpha with every tau
  std::vector<double> tau;    ///< grid of tau (dimensionless)
  bool P0_ratio = true, a_L_ratio = true, omega_b_edge_ratio = true, kappa_ratio = true;
  bool a_L_from_alt = false;  ///< a_L' from the alternative correlation instead of Eq. 18
  /// Multiplicative noise: y (1 + rel_noise z), z standard normal (dimensionless fraction).
  double rel_noise = 0.0;
  bool noise_on_P0 = true;    ///< false: P0' exact (an error-free input of Eqs. 18, 20)
  bool record_uncertainty = false;  ///< set rel_uncertainty = rel_noise on every point
  std::uint64_t seed = 1;
};

/// P0' from Eq. 17, a_L' from Eq. 18 (or alt), w_b'(1) = 1/D from Eq. 20, kappa' from Eq. 24,
/// all at coefficients `c`. Throws InvalidInput on an empty grid or a non-positive value.
FitTable synthetic_points(const CorrelationCoefficients& c, const SyntheticOptions& options);

/// n values from lo to hi, evenly spaced in log (lo, hi > 0).
std::vector<double> log_spaced(double lo, double hi, int n);

}  // namespace roughsphere::fitting
