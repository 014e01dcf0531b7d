#pragma once
// Numbers printed so that they read back to the same double.
#include <optional>
#include <string>
#include <string_view>

namespace roughsphere::datasets {

/// The shortest decimal text that parses back (std::from_chars, strtod) to exactly `x`
/// (std::to_chars' shortest round-trip form, e.g. "0.1", "2.07e+11", "1e-06").
std::string shortest_repr(double x);

/// value * factor for a number already held as a double (from a file): a factor that is the
/// reciprocal of an integer (1e-3 for mm) is applied as a division by that integer (1000), which
/// rounds once instead of twice (1e-3 itself is not exact in binary).
double apply_unit_factor(double value, double factor);

/// Parses decimal text (optional '+', std::from_chars' general format) and scales it by a unit
/// factor. When the factor is a power of ten (mm, um, kN, GPa...), the scaling is done on the
/// decimal exponent before conversion, so "0.81" in mm gives exactly the double nearest 0.81e-3:
/// one rounding, and the SI value prints back in the same digits. nullopt when `text` is not
/// entirely a number.
std::optional<double> parse_scaled_decimal(std::string_view text, double factor);

}  // namespace roughsphere::datasets
