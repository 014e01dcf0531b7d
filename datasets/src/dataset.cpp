#include "roughsphere/datasets/dataset.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/metadata_uncertainty.hpp"
#include "roughsphere/model/parameter_ranges.hpp"

namespace roughsphere::datasets {
namespace {

std::string number(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

class Checker {
 public:
  std::vector<std::string> problems;

  /// Against the one table the model checks too (parameter_ranges.hpp).
  void within(const ranges::Range& range, double value, const char* name) {
    if (auto message = ranges::check(range, value, name)) problems.push_back(*message);
  }

  void array(const char* name, const std::vector<double>& values, std::size_t expected,
             const char* unit, bool allow_zero, const ranges::Range* range = nullptr) {
    if (values.empty()) return;
    if (values.size() != expected) {
      problems.push_back(std::string(name) + " has " + std::to_string(values.size()) +
                         " points but load_N has " + std::to_string(expected));
      return;
    }
    for (std::size_t i = 0; i < values.size(); ++i) {
      const double v = values[i];
      if (range && !ranges::contains(*range, v)) {
        within(*range, v, (std::string(name) + "[" + std::to_string(i) + "]").c_str());
        return;
      }
      const bool ok = std::isfinite(v) && (allow_zero ? v >= 0.0 : v > 0.0);
      if (!ok) {
        problems.push_back(std::string(name) + "[" + std::to_string(i) + "] = " + number(v) +
                           unit_text(unit) + " must be finite and " + (allow_zero ? ">=" : ">") +
                           " 0" + unit_text(unit));
        return;  // one message per array is enough to find the file's problem
      }
    }
  }

 private:
  static std::string unit_text(const char* unit) {
    return *unit ? std::string(" ") + unit : std::string();
  }
};

}  // namespace

std::map<std::string, double> nominal_values_SI(const DataSet& s) {
  std::map<std::string, double> v{{"sigma", s.sigma_m}, {"m", s.slope}, {"rho", s.rho_m}};
  if (s.has_body_moduli() || !s.Eprime_Pa) {
    v["E1"] = s.E1_Pa, v["nu1"] = s.nu1, v["E2"] = s.E2_Pa, v["nu2"] = s.nu2;
  }
  if (s.Eprime_Pa) v["Eprime"] = *s.Eprime_Pa;
  if (s.c1_Pa) v["c1"] = *s.c1_Pa;
  if (s.c2) v["c2"] = *s.c2;
  if (s.H_mic_Pa) v["H_mic"] = *s.H_mic_Pa;
  if (s.mu) v["mu"] = *s.mu;
  // The load's uncertainty against the smallest load: above it, that point's load is unknown.
  if (!s.load_N.empty()) v["load"] = *std::min_element(s.load_N.begin(), s.load_N.end());
  return v;
}

bool is_valid_set_name(const std::string& name) {
  if (name.empty() || name.size() > 100 || name.front() == '.' || name.front() == '-')
    return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

std::vector<std::string> validation_errors(const DataSet& set) {
  Checker c;
  if (!is_valid_set_name(set.name))
    c.problems.push_back("name '" + set.name +
                         "' is not a valid set name (1 to 100 characters from A-Z a-z 0-9 . _ -, "
                         "not starting with '.' or '-')");
  if (set.title.empty()) c.problems.push_back("title is empty");
  // HDF5 strings end at a NUL: one inside a string would be cut silently when written.
  const std::pair<const char*, const std::string*> texts[] = {
      {"title", &set.title}, {"source", &set.source}, {"materials", &set.materials},
      {"digitized", &set.digitized}, {"notes", &set.notes}};
  for (const auto& [key, text] : texts)
    if (text->find('\0') != std::string::npos)
      c.problems.push_back(std::string(key) + " contains a NUL character (U+0000) at byte " +
                           std::to_string(text->find('\0')) + ": a metadata string cannot hold one");
  if (set.source.empty()) c.problems.push_back("source is empty (a citation, or generator and seed)");
  // The same ranges the model checks (parameter_ranges.hpp), so a set that validates also solves.
  if (set.has_body_moduli() || !set.Eprime_Pa) {
    c.within(ranges::E_Pa, set.E1_Pa, "E1_Pa");
    c.within(ranges::nu, set.nu1, "nu1");
    c.within(ranges::E_Pa, set.E2_Pa, "E2_Pa");
    c.within(ranges::nu, set.nu2, "nu2");
  }
  if (set.Eprime_Pa) {
    c.within(ranges::Eprime_Pa, *set.Eprime_Pa, "Eprime_Pa");
    const bool bodies_ok = set.E1_Pa > 0 && set.E2_Pa > 0 && set.nu1 > -1 && set.nu1 < 0.5 &&
                           set.nu2 > -1 && set.nu2 < 0.5;
    if (set.has_body_moduli() && bodies_ok && *set.Eprime_Pa > 0) {
      // Hertz's effective modulus 1/E' = (1 - nu1^2)/E1 + (1 - nu2^2)/E2 (the model's
      // effective_modulus_Pa, which this library cannot call: data flows datasets -> model).
      const double from_bodies =
          1.0 / ((1.0 - set.nu1 * set.nu1) / set.E1_Pa + (1.0 - set.nu2 * set.nu2) / set.E2_Pa);
      if (std::abs(*set.Eprime_Pa / from_bodies - 1.0) > eprime_consistency_tolerance)
        c.problems.push_back("Eprime_Pa = " + number(*set.Eprime_Pa) + " Pa disagrees with E1, nu1, E2, nu2, "
                             "which give E' = " + number(from_bodies) + " Pa (more than 1 % apart): "
                             "give one of the two, or correct it");
    }
  }
  c.within(ranges::rho_m, set.rho_m, "rho_m");
  c.within(ranges::sigma_m, set.sigma_m, "sigma_m");
  if (set.sigma_m > 0.0 && set.sigma_m >= set.rho_m)
    c.problems.push_back("sigma_m = " + number(set.sigma_m) + " m is not smaller than rho_m = " +
                         number(set.rho_m) + " m: the roughness must be much smaller than the radius");
  if (set.sigma_m > 0.0) c.within(ranges::slope, set.slope, "m (slope)");
  if (set.c1_Pa.has_value() != set.c2.has_value())
    c.problems.push_back("c1_Pa and c2 come together: give both or neither");
  if (set.c1_Pa) c.within(ranges::c1_Pa, *set.c1_Pa, "c1_Pa");
  if (set.c2) c.within(ranges::c2, *set.c2, "c2");
  if (set.H_mic_Pa) c.within(ranges::H_mic_Pa, *set.H_mic_Pa, "H_mic_Pa");
  if (set.mu) c.within(ranges::mu, *set.mu, "mu");
  if (set.input_uncertainty) {
    for (const std::string& problem : input_uncertainty_errors(*set.input_uncertainty))
      c.problems.push_back(problem);
    for (const std::string& problem : uncertainty_value_errors(*set.input_uncertainty, nominal_values_SI(set)))
      c.problems.push_back(problem);
  }

  const std::size_t n = set.load_N.size();
  if (n == 0) c.problems.push_back("load_N has no points");
  c.array("load_N", set.load_N, n, "N", false, &ranges::load_N);
  if (set.contact_radius_m.empty() && set.compliance_m.empty())
    c.problems.push_back("neither contact_radius_m nor compliance_m is given");
  c.array("contact_radius_m", set.contact_radius_m, n, "m", false);
  c.array("compliance_m", set.compliance_m, n, "m", false);
  if (!set.contact_radius_uncertainty_m.empty() && set.contact_radius_m.empty())
    c.problems.push_back("contact_radius_uncertainty_m is given without contact_radius_m");
  if (!set.compliance_uncertainty_m.empty() && set.compliance_m.empty())
    c.problems.push_back("compliance_uncertainty_m is given without compliance_m");
  c.array("contact_radius_uncertainty_m", set.contact_radius_uncertainty_m, n, "m", true);
  c.array("compliance_uncertainty_m", set.compliance_uncertainty_m, n, "m", true);
  return c.problems;
}

void validate(const DataSet& set, const std::string& file) {
  const std::vector<std::string> problems = validation_errors(set);
  if (problems.empty()) return;
  std::string message = "data set '" + set.name + "' is invalid: ";
  for (std::size_t i = 0; i < problems.size(); ++i) message += (i ? "; " : "") + problems[i];
  throw DataError(file, 0, message);
}

}  // namespace roughsphere::datasets
