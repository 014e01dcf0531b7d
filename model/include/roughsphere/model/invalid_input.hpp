#pragma once
// Invalid input is an exception whose message names the parameter, its value, its unit and the
// allowed range ("sigma_m = -1e-06 m is out of range: it must be finite and > 0 m").
#include <stdexcept>
#include <string>
#include <string_view>

namespace roughsphere {

class InvalidInput : public std::invalid_argument {
 public:
  InvalidInput(std::string parameter, std::string message)
      : std::invalid_argument(message), parameter_(std::move(parameter)) {}

  /// The name of the offending parameter as the model spells it (`sigma_m`, `load_N`, ...), so
  /// that a front end can translate it to its own option name.
  const std::string& parameter() const noexcept { return parameter_; }

 private:
  std::string parameter_;
};

namespace detail {
[[noreturn, gnu::cold]] void throw_not_positive(std::string_view parameter, double value,
                                               std::string_view unit);
[[noreturn, gnu::cold]] void throw_not_in_range(std::string_view parameter, double value,
                                               std::string_view unit, double lo, double hi);
}  // namespace detail

/// Throws InvalidInput unless `value` is finite and strictly positive. Inline: the check sits on
/// hot paths (the compact model validates every call); only the throw is out of line.
inline void require_positive(std::string_view parameter, double value, std::string_view unit) {
  if (!(value > 0.0 && value <= 1.7976931348623157e308)) detail::throw_not_positive(parameter, value, unit);
}

/// Throws InvalidInput unless `value` is finite and lo <= value <= hi (closed interval).
inline void require_in_range(std::string_view parameter, double value, std::string_view unit,
                             double lo, double hi) {
  // NaN fails both comparisons; lo and hi are finite, so a passing value is finite too.
  if (!(value >= lo && value <= hi)) detail::throw_not_in_range(parameter, value, unit, lo, hi);
}

/// A number for a message, in %g style with 6 significant digits ("2.07e+100", not 100 digits).
std::string format_number(double value);

/// Throws InvalidInput unless `value` is finite and lo < value <= hi, or lo <= value < hi.
enum class Open { lower, upper };
void require_in_half_open(std::string_view parameter, double value, std::string_view unit,
                          double lo, double hi, Open open_end);

}  // namespace roughsphere
