#include "roughsphere/units/uncertainty_text.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace roughsphere::units {

double UncertaintyText::absolute_for(double nominal) const {
  return relative ? value * std::abs(nominal) : value;
}

namespace {
std::string six_digits(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}
}  // namespace

std::optional<std::string> standard_uncertainty_problem(const UncertaintyText& u, double nominal) {
  if (!std::isfinite(u.value)) return std::string("is not finite");
  if (u.relative && !(u.value < 1.0))
    return "is " + six_digits(100.0 * u.value) + " % of the value: a standard uncertainty (one standard "
           "deviation) must be below 100 %";
  if (!u.relative && nominal != 0.0 && !(u.value < std::abs(nominal)))
    return "is not below the value itself (" + six_digits(std::abs(nominal)) +
           " in SI units): a standard uncertainty must be smaller than its value";
  return std::nullopt;
}

UncertaintyText parse_uncertainty(std::string_view text, Dimension d) {
  UncertaintyText u;
  std::string_view t = text;
  while (!t.empty() && t.back() == ' ') t.remove_suffix(1);
  if (!t.empty() && t.back() == '%') {
    t.remove_suffix(1);
    while (!t.empty() && t.back() == ' ') t.remove_suffix(1);
    u.relative = true;
    u.value = parse_quantity(t, Dimension::dimensionless) / 100.0;
  } else {
    u.value = parse_quantity(t, d);
  }
  if (!(u.value >= 0.0))
    throw UnitError("uncertainty '" + std::string(text) +
                    "' is negative: a standard uncertainty must be >= 0 (absolute in " +
                    describe(d) + ", or relative like 10%)");
  return u;
}

}  // namespace roughsphere::units
