#pragma once
// A standard uncertainty as a user writes it: absolute with the quantity's unit ("0.1um",
// "0.5GPa", "0.01" for a dimensionless input) or relative in percent ("10%", "2.5 %").
#include <optional>
#include <string>
#include <string_view>

#include "roughsphere/units/units.hpp"

namespace roughsphere::units {

struct UncertaintyText {
  double value = 0.0;     ///< SI (absolute) or a fraction (relative: "10%" gives 0.1)
  bool relative = false;  ///< true when written in percent
  /// The absolute standard uncertainty for a nominal value (SI): value, or value * |nominal|.
  double absolute_for(double nominal) const;
};

/// Parses "10%" (relative) or a quantity of dimension d (absolute). Throws UnitError naming the
/// text unless the number is finite and >= 0 (a standard uncertainty is never negative).
UncertaintyText parse_uncertainty(std::string_view text, Dimension d);

/// Why `u` cannot be a standard uncertainty of `nominal` (SI), or nullopt. One rule for the
/// command line and the metadata alike: relative 100 % or more, or absolute not below |nominal|
/// (a nominal of 0, e.g. c2 = 0, takes any finite absolute value), says nothing about the value.
std::optional<std::string> standard_uncertainty_problem(const UncertaintyText& u, double nominal);

}  // namespace roughsphere::units
