#pragma once
// The interface between the full model's solver and the asperities: the mean pressure P carried
// by the asperities at a local separation Y of the mean planes (Eq. 7), and dP/dY. The solver
// sees nothing else, so the plastic (Cooper-Mikic-Yovanovich) and elastic (Greenwood-Williamson,
// for Greenwood-Tripp) laws run through the same code. Evaluation is batched (one virtual call per
// Newton iteration, not per node), so the hot loop stays a tight loop inside the law.
#include <cmath>
#include <cstddef>

namespace roughsphere {

/// Local asperity quantities for the radial profiles; has_* say which a law defines.
struct AsperityLocal {
  bool has_microhardness = false;  ///< H_mic and a_s defined (plastic law)
  bool has_real_area = false;      ///< A_r/A_a defined
  double H_mic_Pa = 0.0;           ///< microhardness (Eq. 6) (Pa)
  double a_s_m = 0.0;              ///< mean micro-contact radius (Eq. 5) (m)
  double real_area_ratio = 0.0;    ///< A_r / A_a (dimensionless)
};

class AsperityLaw {
 public:
  virtual ~AsperityLaw() = default;

  /// Short name for reports ("cmy_plastic", "greenwood_williamson").
  virtual const char* name() const noexcept = 0;

  /// P(Y_i) (Pa) and dP/dY(Y_i) (Pa/m) for i < n. P is non-increasing in Y. Below
  /// softening_separation_m() the law returns a smooth monotone continuation, not physics: it
  /// keeps Newton's trial steps well posed, and a solution that reaches it is outside validity.
  virtual void evaluate(const double* Y_m, double* P_Pa, double* dP_dY_Pa_per_m,
                        std::size_t n) const = 0;

  /// The smallest separation at which the law holds (P has its maximum there); -inf if P is
  /// monotone for every Y.
  virtual double softening_separation_m() const noexcept { return -HUGE_VAL; }

  /// Local quantities at separation Y (for profiles only; not on the hot path).
  virtual AsperityLocal local(double Y_m) const = 0;

  /// The separation at which P(Y) = P_Pa, by bracketed bisection on the monotone part; returns
  /// the softening separation if P_Pa exceeds the law's maximum pressure.
  double separation_for_pressure(double P_Pa, double scale_m) const;
};

}  // namespace roughsphere
