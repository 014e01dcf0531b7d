#include "roughsphere/datasets/number_format.hpp"

#include <charconv>
#include <cmath>

namespace roughsphere::datasets {

std::string shortest_repr(double x) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

double apply_unit_factor(double value, double factor) {
  if (factor == 1.0) return value;
  if (factor < 1.0) {
    const double divisor = std::round(1.0 / factor);
    if (divisor <= 9007199254740992.0 && 1.0 / divisor == factor) return value / divisor;
  }
  return value * factor;
}

namespace {
std::optional<double> parse_plain(std::string_view text) {
  if (text.empty()) return std::nullopt;
  const char* first = text.data() + (text.front() == '+' ? 1 : 0);
  const char* last = text.data() + text.size();
  if (first == last) return std::nullopt;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(first, last, v, std::chars_format::general);
  if (ec != std::errc() || end != last) return std::nullopt;
  return v;
}

// k when factor == 10^k exactly as the double the units table holds (1e-3 is 10^-3), else nullopt.
std::optional<int> power_of_ten(double factor) {
  if (!(factor > 0.0)) return std::nullopt;
  const double k = std::round(std::log10(factor));
  if (std::abs(k) > 30) return std::nullopt;
  const std::string text = "1e" + std::to_string(static_cast<int>(k));
  double p = 0.0;
  std::from_chars(text.data(), text.data() + text.size(), p);
  if (p != factor) return std::nullopt;
  return static_cast<int>(k);
}
}  // namespace

std::optional<double> parse_scaled_decimal(std::string_view text, double factor) {
  const std::optional<double> plain = parse_plain(text);
  if (!plain || factor == 1.0 || !std::isfinite(*plain)) return plain;
  const std::optional<int> k = power_of_ten(factor);
  if (!k) return *plain * factor;
  // Move the decimal exponent: "0.81" -> "0.81e-3", "1.5e2" -> "1.5e-1".
  std::string_view mantissa = text;
  long exponent = 0;
  const auto e = text.find_first_of("eE");
  if (e != std::string_view::npos) {
    mantissa = text.substr(0, e);
    std::string_view exp_text = text.substr(e + 1);
    if (!exp_text.empty() && exp_text.front() == '+') exp_text.remove_prefix(1);
    const auto [end, ec] = std::from_chars(exp_text.data(), exp_text.data() + exp_text.size(), exponent);
    if (ec != std::errc() || end != exp_text.data() + exp_text.size()) return *plain * factor;
    // A number that parsed with an exponent this large ("0e9223372036854775807") is zero or has
    // as many digits as its exponent: exponent + k must not overflow, one rounding more is fine.
    constexpr long max_exponent = 1000000;
    if (exponent > max_exponent || exponent < -max_exponent) return *plain * factor;
  }
  const std::string shifted = std::string(mantissa) + "e" + std::to_string(exponent + *k);
  const std::optional<double> v = parse_plain(shifted);
  return v ? v : std::optional<double>(*plain * factor);
}

}  // namespace roughsphere::datasets
