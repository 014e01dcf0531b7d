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

/// Throws InvalidInput unless `value` is finite and strictly positive.
void require_positive(std::string_view parameter, double value, std::string_view unit);

/// Throws InvalidInput unless `value` is finite and lo <= value <= hi (closed interval).
void require_in_range(std::string_view parameter, double value, std::string_view unit, double lo,
                      double hi);

/// Throws InvalidInput unless `value` is finite and lo < value <= hi, or lo <= value < hi.
enum class Open { lower, upper };
void require_in_half_open(std::string_view parameter, double value, std::string_view unit,
                          double lo, double hi, Open open_end);

}  // namespace roughsphere
