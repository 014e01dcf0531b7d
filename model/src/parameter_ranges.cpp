#include "roughsphere/model/parameter_ranges.hpp"

#include <cmath>
#include <sstream>

#include "roughsphere/model/invalid_input.hpp"

namespace roughsphere::ranges {
namespace {

std::string number(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

std::string with_unit(std::string text, std::string_view unit) {
  if (!unit.empty()) (text += ' ') += unit;
  return text;
}

}  // namespace

std::string allowed(const Range& r) {
  return with_unit(std::string(r.lo_open ? "(" : "[") + number(r.lo) + ", " + number(r.hi) +
                       (r.hi_open ? ")" : "]"),
                   r.unit);
}

bool contains(const Range& r, double v) noexcept {
  // NaN fails every comparison; the ends are finite, so a value inside is finite.
  // -0 is not in a range closed at +0 (sigma = -0 passed an import, then failed in the report).
  const bool above = r.lo_open ? v > r.lo : (v >= r.lo && !(v == 0.0 && r.lo == 0.0 && std::signbit(v)));
  const bool below = r.hi_open ? v < r.hi : v <= r.hi;
  const bool in_gap = v != 0.0 && std::abs(v) < r.smallest_nonzero;
  return above && below && !in_gap;
}

std::string outside_message(const Range& r, double value, std::string_view name) {
  const bool in_gap = value != 0.0 && std::abs(value) < r.smallest_nonzero;
  return with_unit(std::string(name.empty() ? r.name : name) + " = " + number(value), r.unit) +
         " is outside " + allowed(r) + (in_gap ? with_unit("; a nonzero value must be at least " +
                                                               number(r.smallest_nonzero), r.unit)
                                               : std::string()) +
         " (" + std::string(r.reason) + ")";
}

std::optional<std::string> check(const Range& r, double value, std::string_view name) {
  if (contains(r, value)) return std::nullopt;
  return outside_message(r, value, name);
}

void require(const Range& r, double value, std::string_view name) {
  if (!contains(r, value))
    throw InvalidInput(std::string(name.empty() ? r.name : name), outside_message(r, value, name));
}

}  // namespace roughsphere::ranges
