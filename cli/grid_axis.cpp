#include "grid_axis.hpp"

#include <cmath>
#include <sstream>

#include "option_error.hpp"
#include "roughsphere/units/units.hpp"

namespace roughsphere::cli {
namespace {

double number(const std::string& option, const std::string& text) {
  try {
    return units::parse_quantity(text, units::Dimension::dimensionless);
  } catch (const units::UnitError& e) {
    throw OptionError(option, e.what());
  }
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, sep);) parts.push_back(part);
  return parts;
}

}  // namespace

std::vector<double> parse_grid_axis(const std::string& option, const std::string& text) {
  const auto fields = split(text, ':');
  if (fields.size() == 4 && (fields[0] == "log" || fields[0] == "lin")) {
    const double lo = number(option, fields[1]), hi = number(option, fields[2]);
    const double n = number(option, fields[3]);
    if (!(n >= 1 && n <= 100000 && n == std::floor(n)))
      throw OptionError(option, "'" + fields[3] + "' must be a whole number of points in [1, 100000]");
    const bool log = fields[0] == "log";
    if (log && !(lo > 0 && hi > 0))
      throw OptionError(option, "a log axis needs LO > 0 and HI > 0 (got '" + text + "')");
    const int count = static_cast<int>(n);
    std::vector<double> values;
    for (int i = 0; i < count; ++i) {
      const double t = count == 1 ? 0.0 : static_cast<double>(i) / (count - 1);
      values.push_back(log ? std::exp(std::log(lo) + t * (std::log(hi) - std::log(lo))) : lo + t * (hi - lo));
    }
    return values;
  }
  if (text.find(':') != std::string::npos)
    throw OptionError(option, "'" + text + "' is not an axis: use log:LO:HI:N, lin:LO:HI:N or a,b,c");
  std::vector<double> values;
  for (const std::string& part : split(text, ',')) values.push_back(number(option, part));
  if (values.empty()) throw OptionError(option, "empty axis");
  return values;
}

}  // namespace roughsphere::cli
