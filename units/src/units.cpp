#include "roughsphere/units/units.hpp"
#include "roughsphere/units/quote.hpp"

#include <array>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <utility>

namespace roughsphere::units {
namespace {

struct UnitEntry {
  std::string_view name;
  double factor;
};

// "um", the micro sign (U+00B5) and the Greek small mu (U+03BC, its look-alike, which many
// keyboards and fonts produce) all mean micrometre; names are case-sensitive on purpose.
constexpr std::array<UnitEntry, 8> length_units{{{"m", 1.0},
                                                 {"cm", 1e-2},
                                                 {"mm", 1e-3},
                                                 {"um", 1e-6},
                                                 {"\xC2\xB5m", 1e-6},
                                                 {"\xCE\xBCm", 1e-6},
                                                 {"nm", 1e-9},
                                                 {"km", 1e3}}};
constexpr std::array<UnitEntry, 4> pressure_units{
    {{"Pa", 1.0}, {"kPa", 1e3}, {"MPa", 1e6}, {"GPa", 1e9}}};
constexpr std::array<UnitEntry, 8> force_units{
    {{"N", 1.0}, {"mN", 1e-3}, {"uN", 1e-6}, {"\xC2\xB5N", 1e-6}, {"\xCE\xBCN", 1e-6}, {"kN", 1e3}, {"MN", 1e6}, {"GN", 1e9}}};
// "1e10/m^2" (the form --help shows) reads as 1e10 1/m^2.
constexpr std::array<UnitEntry, 6> per_area_units{
    {{"1/m^2", 1.0}, {"1/mm^2", 1e6}, {"1/um^2", 1e12}, {"/m^2", 1.0}, {"/mm^2", 1e6}, {"/um^2", 1e12}}};

template <std::size_t N>
std::string join(const std::array<UnitEntry, N>& table) {
  std::string out;
  for (const auto& e : table) {
    if (!out.empty()) out += ", ";
    out += e.name;
  }
  return out;
}

template <std::size_t N>
const UnitEntry* find(const std::array<UnitEntry, N>& table, std::string_view unit) {
  for (const auto& e : table)
    if (e.name == unit) return &e;
  return nullptr;
}

const UnitEntry* lookup(std::string_view unit, Dimension d) {
  switch (d) {
    case Dimension::length: return find(length_units, unit);
    case Dimension::pressure: return find(pressure_units, unit);
    case Dimension::force: return find(force_units, unit);
    case Dimension::per_area: return find(per_area_units, unit);
    case Dimension::dimensionless: return nullptr;
  }
  return nullptr;
}

/// Beyond this decimal exponent a number is scaled by multiplication (see below).
constexpr long max_decimal_exponent = 1000000;

/// The number text [first, last) times factor = 10^k, rounded once: the decimal exponent is moved
/// before parsing ("0.81" mm -> "0.81e-3" m), because 0.81 * 1e-3 rounds twice and misses the
/// double nearest 0.00081.
/// `plain` is the number's own value, already parsed from the same text.
double scaled_by_power_of_ten(const std::string& quoted, const char* first, const char* last,
                              double plain, double factor) {
  const long k = std::lround(std::log10(factor));
  std::string text(first, last);
  long exponent = 0;
  const std::size_t e = text.find_first_of("eE");
  if (e != std::string::npos) {
    errno = 0;
    exponent = std::strtol(text.c_str() + e + 1, nullptr, 10);
    // A number that parsed with an exponent this large ("0e9223372036854775807") is zero or has
    // as many digits as its exponent: the exponent + k below must not overflow, and one rounding
    // more does not matter there.
    if (errno == ERANGE || exponent > max_decimal_exponent || exponent < -max_decimal_exponent) {
      const double value = plain * factor;
      if (!std::isfinite(value)) throw UnitError(quoted + " is out of the range of a double");
      return value;
    }
    text.resize(e);
  }
  text += "e" + std::to_string(exponent + k);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    throw UnitError(quoted + " is out of the range of a double");
  return value;
}

}  // namespace

std::string describe(Dimension d) {
  switch (d) {
    case Dimension::length: return "length (m)";
    case Dimension::pressure: return "pressure (Pa)";
    case Dimension::force: return "force (N)";
    case Dimension::per_area: return "areal density (1/m^2)";
    case Dimension::dimensionless: return "dimensionless number";
  }
  return "quantity";
}

std::string accepted_units(Dimension d) {
  switch (d) {
    case Dimension::length: return join(length_units);
    case Dimension::pressure: return join(pressure_units);
    case Dimension::force: return join(force_units);
    case Dimension::per_area: return join(per_area_units);
    case Dimension::dimensionless: return "no unit";
  }
  return {};
}

double unit_factor(std::string_view unit, Dimension d) {
  if (unit.empty()) return 1.0;
  if (const UnitEntry* e = lookup(unit, d)) return e->factor;
  throw UnitError("unknown unit " + quote_for_message(unit) + " for a " + describe(d) +
                  "; accepted: " + accepted_units(d));
}

double parse_quantity(std::string_view text, Dimension d) {
  const std::string quoted = units::quote_for_message(text);
  std::string_view s = text;
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  if (s.empty()) throw UnitError("empty value where a " + describe(d) + " was expected");

  // std::from_chars does not take a leading '+'; accept it by hand.
  const bool plus = s.front() == '+';
  const char* first = s.data() + (plus ? 1 : 0);
  const char* last = s.data() + s.size();
  double value = 0.0;
  const auto [end, ec] = std::from_chars(first, last, value, std::chars_format::general);
  if (ec == std::errc::result_out_of_range)
    throw UnitError(quoted + " is out of the range of a double");
  if (ec != std::errc() || end == first)
    throw UnitError(quoted + " is not a number (expected a " + describe(d) + ", e.g. " +
                    (d == Dimension::dimensionless ? std::string("-0.23")
                                                   : "1.5 with a unit: " + accepted_units(d)) +
                    ")");
  if (!std::isfinite(value)) throw UnitError(quoted + " is not a finite number");

  std::string_view unit(end, static_cast<std::size_t>(last - end));
  if (!unit.empty() && unit.front() == ' ') unit.remove_prefix(1);
  if (unit.empty()) return value;
  if (d == Dimension::dimensionless)
    throw UnitError(quoted + " carries a unit '" + std::string(unit) +
                    "' but a dimensionless number was expected");
  if (const UnitEntry* e = lookup(unit, d))
    return scaled_by_power_of_ten(quoted, first, end, value, e->factor);
  throw UnitError(quoted + " has an unknown unit '" + std::string(unit) + "' for a " +
                  describe(d) + "; accepted (case-sensitive): " + accepted_units(d));
}

}  // namespace roughsphere::units
