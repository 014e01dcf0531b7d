#pragma once
// The one table of allowed input ranges. Every reader of a contact's inputs (the model's own
// checks, `datasets import` and `validate`, `solve`, `sweep`, scenes, the coefficients reader)
// checks against these entries, so that what one accepts the others accept too, and all of them
// refuse with the same message: "NAME = VALUE UNIT is outside ALLOWED (reason)".
//
// This header and its .cpp form a leaf library (roughsphere::parameter_ranges) with no
// dependencies, shared by the model and the data-set library: the data sets still do not depend
// on the model's computation, only on the table both must agree on.
#include <optional>
#include <string>
#include <string_view>

namespace roughsphere::ranges {

/// One named input: its SI unit, its allowed interval (each end open or closed) and why.
/// Ends are finite, so a value inside is finite too (NaN and infinities are always outside).
struct Range {
  std::string_view name;  ///< as the model spells it (sigma_m, load_N, ...)
  std::string_view unit;  ///< SI unit, empty when dimensionless
  double lo;
  double hi;
  bool lo_open;
  bool hi_open;
  std::string_view reason;
  /// Above 0, values below this are outside too (0 itself stays in a range that holds it): a
  /// subnormal roughness overflowed the Greenwood-Tripp solve (sigma 1e-320 m crashed it).
  double smallest_nonzero = 0.0;
};

// Plausibility bounds sit far outside any engineering contact, so that a unit slip or a typo
// ("1e30N", "2 mm" for a roughness) is refused instead of solved.
inline constexpr Range rho_m{"rho_m", "m", 0.0, 1e4, true, false,
                             "a radius of curvature up to 10 km: the full model's hard-case sweep "
                             "reaches tau = 1e5 at millinewtons with radii of hundreds of metres"};
inline constexpr Range rho_body_m{"rho1_m", "m", 0.0, 1e4, true, false,
                                  "a body's radius, up to 10 km like the effective radius"};
inline constexpr Range Eprime_Pa{"Eprime_Pa", "Pa", 1e3, 1e13, false, false,
                                 "an effective modulus from 1 kPa (soft gels) to 10 TPa (diamond "
                                 "is about 1 TPa)"};
inline constexpr Range E_Pa{"E1_Pa", "Pa", 1e3, 1e13, false, false,
                            "a Young's modulus from 1 kPa to 10 TPa, like E'"};
// Isotropic linear elasticity has a positive-definite strain energy only for a positive bulk
// modulus K = E / (3 (1 - 2 nu)) and shear modulus G = E / (2 (1 + nu)): -1 < nu < 1/2, both ends
// open. nu = 1/2 (incompressible) is a limit a real material approaches (rubber 0.4999), and
// nu = -1 makes Eq. 1's (1 - nu^2) vanish: the body would have no compliance at all.
inline constexpr Range nu{"nu1", "", -1.0, 0.5, true, true,
                          "a Poisson's ratio: K > 0 and G > 0 need -1 < nu < 0.5"};
inline constexpr Range sigma_m{"sigma_m", "m", 0.0, 1e-3, false, false,
                               "an RMS roughness up to 1 mm; 0 is the smooth (Hertz) case; a bare "
                               "number is metres",
                               // far below any surface; the tests' dimensionless cases reach 1e-13 m
                               1e-30};
inline constexpr Range slope{"slope", "", 0.0, 10.0, true, false,
                             "a mean absolute asperity slope, 10 is already 84 degrees"};
inline constexpr Range load_N{"load_N", "N", 0.0, 1e9, true, false, "a normal load up to 1 GN"};
inline constexpr Range c1_Pa{"c1_Pa", "Pa", 1e6, 1e12, false, false,
                             "Vickers microhardness coefficient from 1 MPa to 1 TPa (diamond is "
                             "about 0.1 TPa)"};
inline constexpr Range H_mic_Pa{"H_mic_Pa", "Pa", 1e6, 1e12, false, false,
                                "a microhardness from 1 MPa to 1 TPa, like c1"};
inline constexpr Range c2{"c2", "", -1.0, 0.0, true, false,
                          "the microhardness exponent of the CMY law, -1 < c2 <= 0"};
inline constexpr Range mu{"mu", "", 1e-3, 1e6, false, false,
                          "Greenwood-Tripp's dimensionless summit parameter, over the span the "
                          "elastic-asperity law is evaluated for"};
inline constexpr Range tolerance{"tolerance", "", 1e-6, 0.1, false, false,
                                 "the full model's relative tolerance: below 1e-6 the grid "
                                 "refinement does not converge, above 10 % it is not a result"};
// The dimensionless groups of the sweep axes (Eqs. 15-16): alpha = sigma rho / a_H^2 and
// tau = rho / a_H, positive; the bounds are the widest the full model was run on.
inline constexpr Range alpha{"alpha", "", 0.0, 1e3, true, false,
                             "the roughness parameter sigma rho / a_H^2 (Eq. 15), > 0"};
inline constexpr Range tau{"tau", "", 1.0, 1e6, false, false,
                           "tau = rho / a_H (Eq. 16): the contact must be smaller than the radius"};
inline constexpr Range c1_over_Eprime{"c1_over_Eprime", "", 1e-4, 1.0, false, false,
                                      "c1 / E', microhardness to modulus: metals are near 0.01 to "
                                      "0.1; with the sweep's E' = 112 GPa the ends give c1 = 11 MPa "
                                      "and 112 GPa, inside c1's range"};

// The compact model's correlation coefficients (correlations.hpp), as a coefficients file may
// replace them. Signs are what keep the results physical: Eq. 17's c[0] > 0 keeps 0 < P0' <= 1,
// Eq. 18's and the alternative's c[0] > 0 keep a_L' > 0, Eq. 20's exponent > 0 keeps D between
// c[0] - c[1] and c[0]. The pairwise conditions (Eq. 18's upper branch and Eq. 20's D positive
// over 0 < P0' <= 1) are checked by the reader from these entries' values.
inline constexpr Range eq17_scale{"eq17[0]", "", 0.0, 100.0, true, false,
                                  "Eq. 17's factor of alpha: > 0, or P0' leaves (0, 1]"};
inline constexpr Range eq17_exponent{"eq17[1]", "", -1.0, 1.0, false, false,
                                     "Eq. 17's exponent of tau (paper 0.075)"};
inline constexpr Range eq18_lower_scale{"eq18[0]", "", 0.0, 100.0, true, false,
                                        "Eq. 18's lower branch factor: > 0, or a_L' <= 0"};
inline constexpr Range eq18_upper{"eq18[1]", "", -100.0, 100.0, false, false,
                                  "Eq. 18's upper branch coefficient (paper 3.51 and 2.51)"};
inline constexpr Range eq20_terms{"eq20[0]", "", -100.0, 100.0, false, false,
                                  "Eq. 20's denominator coefficients (paper 4.79 and 3.17)"};
inline constexpr Range eq20_exponent{"eq20[2]", "", 0.0, 20.0, true, false,
                                     "Eq. 20's exponent of P0': > 0 (paper 3.13)"};
inline constexpr Range alt_scale{"alt[0]", "", 0.0, 100.0, true, false,
                                 "the alternative radius correlation's factor: > 0, or a_L' <= 0"};
inline constexpr Range alt_offset{"alt[1]", "", 0.0, 100.0, false, false,
                                  "the alternative's term added to alpha: >= 0, or the square root "
                                  "can go negative"};
inline constexpr Range alt_exponent{"alt[2]", "", -1.0, 1.0, false, false,
                                    "the alternative's exponents of tau (paper 0.056 and 0.028)"};
inline constexpr Range eq18_branch_point{"eq18_branch_point", "", 0.0, 1.0, true, false,
                                         "a value of P0', in (0, 1]"};
inline constexpr Range eq18_lower_limit{"eq18_lower_limit", "", 0.0, 1.0, true, false,
                                        "a value of P0', in (0, 1]"};

/// The interval as the messages print it: "(0, 10000] m", "(-1, 0.5)".
std::string allowed(const Range& range);

/// True when `value` is inside the range (so finite).
bool contains(const Range& range, double value) noexcept;

/// "NAME = VALUE UNIT is outside ALLOWED (reason)", with `name` in place of the table's name when
/// given (a reader names the value as its user wrote it: "sigma", "--c2", "eq17[0]").
std::string outside_message(const Range& range, double value, std::string_view name = {});

/// std::nullopt when the value is inside, else outside_message(range, value, name).
std::optional<std::string> check(const Range& range, double value, std::string_view name = {});

/// Throws roughsphere::InvalidInput (parameter `name`, or the table's name) with
/// outside_message unless the value is inside: the model's form of check().
void require(const Range& range, double value, std::string_view name = {});

}  // namespace roughsphere::ranges
