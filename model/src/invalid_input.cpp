#include "roughsphere/model/invalid_input.hpp"

#include <cmath>
#include <sstream>

namespace roughsphere {
namespace {

std::string describe(std::string_view parameter, double value, std::string_view unit) {
  std::ostringstream out;
  out.precision(6);
  out << parameter << " = " << value;
  if (!unit.empty()) out << ' ' << unit;
  return out.str();
}

std::string with_unit(double v, std::string_view unit) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  if (!unit.empty()) out << ' ' << unit;
  return out.str();
}

[[noreturn]] void fail(std::string_view parameter, double value, std::string_view unit,
                       const std::string& requirement) {
  throw InvalidInput(std::string(parameter), describe(parameter, value, unit) +
                                                 " is out of range: it must be finite and " +
                                                 requirement);
}

}  // namespace

std::string format_number(double value) { return with_unit(value, ""); }

namespace detail {

void throw_not_positive(std::string_view parameter, double value, std::string_view unit) {
  fail(parameter, value, unit, unit.empty() ? std::string("> 0") : "> 0 " + std::string(unit));
}

void throw_not_in_range(std::string_view parameter, double value, std::string_view unit, double lo,
                        double hi) {
  fail(parameter, value, unit,
         "in [" + with_unit(lo, "") + ", " + with_unit(hi, "") + "]" +
             (unit.empty() ? std::string() : " " + std::string(unit)));
}

}  // namespace detail

void require_in_half_open(std::string_view parameter, double value, std::string_view unit,
                          double lo, double hi, Open open_end) {
  const bool ok = open_end == Open::lower ? (value > lo && value <= hi) : (value >= lo && value < hi);
  if (!std::isfinite(value) || !ok) {
    const std::string range = open_end == Open::lower
                                  ? "in (" + with_unit(lo, "") + ", " + with_unit(hi, "") + "]"
                                  : "in [" + with_unit(lo, "") + ", " + with_unit(hi, "") + ")";
    fail(parameter, value, unit,
         range + (unit.empty() ? std::string() : " " + std::string(unit)));
  }
}

}  // namespace roughsphere
