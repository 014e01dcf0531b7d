#pragma once
// Values that are allowed but almost surely a unit slip (issue 12: `--rho 12.7` is 12.7 m): a
// sphere radius above 1 m, an RMS roughness above 0.1 mm, a load above 1 MN. Such a value is
// accepted and warned about, naming the likely intended unit. Kept apart from the table of
// allowed ranges (model/parameter_ranges.hpp): these are not limits, only warnings.
#include <cstdio>
#include <optional>
#include <string>

namespace roughsphere::units {

enum class PlausibleQuantity { radius, roughness, load };

struct PlausibilityLimit {
  const char* name;          ///< "rho", "sigma", "F"
  double above_SI;           ///< warn above this (m, m, N)
  const char* si_unit;       ///< "m", "m", "N"
  const char* limit_text;    ///< "1 m", "0.1 mm", "1 MN"
  const char* likely_unit;   ///< the unit a bare or mis-prefixed number was probably meant in
};

inline const PlausibilityLimit& plausibility_limit(PlausibleQuantity q) {
  static const PlausibilityLimit limits[] = {
      {"rho", 1.0, "m", "1 m", "mm"},
      {"sigma", 1e-4, "m", "0.1 mm", "um"},
      {"F", 1e6, "N", "1 MN", "N"},
  };
  return limits[static_cast<int>(q)];
}

/// The number at the start of a value as written ("12.7" of "12.7", "12.7 m", "5000kN").
inline std::string leading_number(const std::string& text) {
  const auto b = text.find_first_not_of(" \t");
  if (b == std::string::npos) return text;
  const auto e = text.find_first_not_of("0123456789.eE+-", b);
  std::string n = text.substr(b, e == std::string::npos ? std::string::npos : e - b);
  // "5e" of "5em" is no number; keep only what precedes a trailing exponent letter.
  while (!n.empty() && (n.back() == 'e' || n.back() == 'E' || n.back() == '+' || n.back() == '-')) n.pop_back();
  return n.empty() ? text : n;
}

/// When `si` is implausible for `q`: "--rho 12.7 is 12.7 m, above 1 m; did you mean 12.7mm?"
/// (`who` names the option or key, `as_written` the value as the user wrote it); else nullopt.
/// A load with a unit prefix ("5000kN") suggests the bare unit ("5000N"); a bare load suggests
/// mN.
inline std::optional<std::string> implausible_value(PlausibleQuantity q, double si, const std::string& who,
                                                    const std::string& as_written,
                                                    const std::string& si_text) {
  const PlausibilityLimit& l = plausibility_limit(q);
  if (!(si > l.above_SI)) return std::nullopt;
  const std::string number = leading_number(as_written);
  const bool has_unit = as_written.find_first_not_of("0123456789.eE+- \t") != std::string::npos;
  std::string unit = l.likely_unit;
  if (q == PlausibleQuantity::load && !has_unit) unit = "mN";
  return who + " " + as_written + " is " + si_text + " " + l.si_unit + ", above " + l.limit_text +
         " (accepted, but likely a unit slip); did you mean " + number + unit + "?";
}

/// A Young's or effective modulus below this is allowed (polymers, rubbers, gels) but, for the
/// metals and ceramics the paper's contacts are made of (40 to 400 GPa), almost surely MPa typed
/// for GPa: "207 MPa" for steel's 207 GPa.
inline constexpr double modulus_plausible_above_Pa = 1e9;

/// When `si_Pa` is below modulus_plausible_above_Pa: "E1 = 207 MPa is below 1 GPa (accepted: ...);
/// did you mean 207 GPa?"; else nullopt. `who` names the key or option.
inline std::optional<std::string> implausible_modulus(double si_Pa, const std::string& who) {
  if (!(si_Pa < modulus_plausible_above_Pa) || !(si_Pa > 0)) return std::nullopt;
  char mpa[32];
  std::snprintf(mpa, sizeof mpa, "%.6g", si_Pa / 1e6);
  return who + " " + mpa + " MPa is below 1 GPa (accepted: polymers and rubbers are that soft, but metals "
         "are 40 to 400 GPa, so this is likely a unit slip); did you mean " + mpa + " GPa?";
}

}  // namespace roughsphere::units
