#pragma once
// Human units at the edges: "25mm", "1.2um", "112GPa", "50N", "-0.23" become SI doubles here and
// nowhere else. A bare number is taken as SI.
#include <stdexcept>
#include <string>
#include <string_view>

namespace roughsphere::units {

enum class Dimension { length, pressure, force, per_area, dimensionless };

/// "length (m)", "pressure (Pa)", ...
std::string describe(Dimension d);

/// The accepted unit spellings for a dimension, e.g. "m, cm, mm, um, nm".
std::string accepted_units(Dimension d);

class UnitError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Parses a number with an optional unit (one optional space between them) into SI. Throws
/// UnitError naming the text, the dimension and the accepted units on anything else: an unknown
/// or misspelt unit (units are case-sensitive: "uM" is not "um"), trailing text, NaN or inf.
double parse_quantity(std::string_view text, Dimension d);

/// Scale factor from a unit name to SI for the given dimension, or throws UnitError.
double unit_factor(std::string_view unit, Dimension d);

}  // namespace roughsphere::units
