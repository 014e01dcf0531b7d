#include "roughsphere/datasets/metadata_uncertainty.hpp"

#include <cmath>
#include <cstdio>

#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/number_format.hpp"

namespace roughsphere::datasets {

namespace {

using units::Dimension;

struct UncertainKey {
  const char* key;
  Dimension dimension;
};
// The metadata's own names (metadata.cpp), plus Eprime and the load of the points.
constexpr UncertainKey uncertain_keys[] = {
    {"sigma", Dimension::length},   {"m", Dimension::dimensionless},  {"rho", Dimension::length},
    {"E1", Dimension::pressure},    {"nu1", Dimension::dimensionless}, {"E2", Dimension::pressure},
    {"nu2", Dimension::dimensionless}, {"c1", Dimension::pressure},   {"c2", Dimension::dimensionless},
    {"H_mic", Dimension::pressure}, {"mu", Dimension::dimensionless}, {"Eprime", Dimension::pressure},
    {"load", Dimension::force}};

const UncertainKey* find(const std::string& key) {
  for (const UncertainKey& k : uncertain_keys)
    if (key == k.key) return &k;
  return nullptr;
}

}  // namespace

std::string uncertainty_keys() {
  std::string s;
  for (const UncertainKey& k : uncertain_keys) s += (s.empty() ? "" : ", ") + std::string(k.key);
  return s;
}

std::string uncertainty_si_unit(const std::string& key) {
  const UncertainKey* k = find(key);
  if (!k) return "";
  switch (k->dimension) {
    case Dimension::length: return "m";
    case Dimension::pressure: return "Pa";
    case Dimension::force: return "N";
    default: return "";
  }
}

namespace {
std::string percent_text(double fraction) {  // 0.07 -> "7", not 7.000000000000001
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", 100 * fraction);
  return text;
}
}  // namespace

std::string describe_uncertainties(const std::map<std::string, units::UncertaintyText>& u) {
  std::string s;
  for (const auto& [key, v] : u) {
    const std::string unit = uncertainty_si_unit(key);
    s += (s.empty() ? "" : ", ") + key + " = " +
         (v.relative ? percent_text(v.value) + " %" : shortest_repr(v.value) + (unit.empty() ? "" : " " + unit));
  }
  return s;
}

InputUncertainties read_uncertainty_table(const toml::value& table, const std::string& file) {
  const std::size_t table_line = table.location().line();
  if (!table.is_table())
    throw DataError(file, table_line, "[uncertainty] must be a table of standard uncertainties, "
                                      "e.g. sigma = \"10 %\", c1 = \"0.5 GPa\"");
  InputUncertainties out;
  for (const auto& [key, v] : table.as_table()) {
    const std::size_t line = v.location().line();
    const UncertainKey* spec = find(key);
    if (!spec)
      throw DataError(file, line, "unknown key '" + key + "' in [uncertainty] (known: " +
                                      uncertainty_keys() + ")");
    units::UncertaintyText u;
    const std::string where = "uncertainty." + key;
    if (v.is_floating() || v.is_integer()) {
      u.value = v.is_floating() ? v.as_floating() : static_cast<double>(v.as_integer());  // SI
      if (!(u.value >= 0.0) || !std::isfinite(u.value))
        throw DataError(file, line, where + " = " + std::to_string(u.value) +
                                        " must be a finite standard uncertainty >= 0");
    } else if (v.is_string()) {
      try {
        u = units::parse_uncertainty(v.as_string().str, spec->dimension);
      } catch (const units::UnitError& e) {
        throw DataError(file, line, where + ": " + e.what());
      }
    } else {
      throw DataError(file, line, where + " must be a standard uncertainty: \"10 %\" (relative), "
                                          "a quantity with a unit or a bare SI number");
    }
    // A relative standard uncertainty of 100 % or more says nothing about the value; it is far
    // more likely a slip (an expanded uncertainty, or a percent typed for a fraction).
    if (u.relative && !(u.value < 1.0))
      throw DataError(file, line, where + " = " + v.as_string().str +
                                      " is 100 % or more of the value: give a standard uncertainty "
                                      "(one standard deviation) below 100 %");
    out.u[key] = u;
    out.line[key] = line;
  }
  return out;
}

std::vector<std::string> input_uncertainty_errors(const std::map<std::string, units::UncertaintyText>& u) {
  std::vector<std::string> problems;
  for (const auto& [key, v] : u) {
    if (!find(key))
      problems.push_back("input uncertainty of unknown key '" + key + "' (known: " + uncertainty_keys() + ")");
    else if (!(v.value >= 0.0) || !std::isfinite(v.value))
      problems.push_back("input uncertainty of " + key + " = " + shortest_repr(v.value) +
                         " must be finite and >= 0");
    else if (v.relative && !(v.value < 1.0))
      problems.push_back("relative input uncertainty of " + key + " = " + shortest_repr(100 * v.value) +
                         " % must be below 100 %");
  }
  return problems;
}

std::vector<std::string> uncertainty_value_errors(const std::map<std::string, units::UncertaintyText>& u,
                                                  const std::map<std::string, double>& nominal_SI) {
  std::vector<std::string> problems;
  for (const auto& [key, v] : u) {
    const auto it = nominal_SI.find(key);
    if (v.relative || it == nominal_SI.end() || it->second == 0.0 || !(v.value >= std::abs(it->second))) continue;
    const std::string unit = uncertainty_si_unit(key);
    const std::string in_unit = unit.empty() ? "" : " " + unit;
    problems.push_back("the input uncertainty of " + key + " = " + shortest_repr(v.value) + in_unit +
                       " is not smaller than " + key + " = " + shortest_repr(it->second) + in_unit +
                       " itself: give a standard uncertainty (one standard deviation) below the value, "
                       "in the value's unit (or relative, e.g. \"5 %\")");
  }
  return problems;
}

std::string to_uncertainty_text(const std::map<std::string, units::UncertaintyText>& u) {
  std::string s;
  for (const auto& [key, v] : u) {
    s += (s.empty() ? "" : "; ") + key + " = ";
    s += v.relative ? shortest_repr(100.0 * v.value) + " %" : shortest_repr(v.value);
  }
  return s;
}

std::map<std::string, units::UncertaintyText> read_uncertainty_text(const std::string& text,
                                                                    const std::string& file,
                                                                    const std::string& where) {
  std::map<std::string, units::UncertaintyText> out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find("; ", start);
    if (end == std::string::npos) end = text.size();
    const std::string item = text.substr(start, end - start);
    const std::size_t eq = item.find(" = ");
    const UncertainKey* spec = eq == std::string::npos ? nullptr : find(item.substr(0, eq));
    if (!spec) throw DataError(file, 0, where + ": cannot read input uncertainty '" + item + "'");
    try {
      out[spec->key] = units::parse_uncertainty(item.substr(eq + 3), spec->dimension);
    } catch (const units::UnitError& e) {
      throw DataError(file, 0, where + ": input uncertainty of " + spec->key + ": " + e.what());
    }
    start = end + 2;
  }
  return out;
}

std::string to_uncertainty_toml(const std::map<std::string, units::UncertaintyText>& u) {
  std::string t = "\n[uncertainty]  # standard uncertainties: relative in %, absolute in SI\n";
  for (const auto& [key, v] : u) {
    std::string value = v.relative ? "\"" + shortest_repr(100.0 * v.value) + " %\"" : shortest_repr(v.value);
    if (!v.relative && value.find_first_of(".eEn") == std::string::npos) value += ".0";
    t += key + " = " + value + "\n";
  }
  return t;
}

}  // namespace roughsphere::datasets
