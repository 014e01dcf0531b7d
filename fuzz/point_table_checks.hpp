#pragma once
// The promises of csv_import.hpp about a PointTable that was returned (not refused), shared by the
// CSV and WebPlotDigitizer harnesses.
#include <cmath>
#include <vector>

#include "fuzz_input_file.hpp"
#include "roughsphere/datasets/csv_import.hpp"

namespace roughsphere::fuzz {

inline bool all_finite_positive(const std::vector<double>& v) {
  for (double x : v)
    if (!(std::isfinite(x) && x > 0.0)) return false;
  return true;
}

inline bool all_finite_non_negative(const std::vector<double>& v) {
  for (double x : v)
    if (!(std::isfinite(x) && x >= 0.0)) return false;
  return true;
}

/// Loads present, at least one measured quantity, every array empty or as long as the loads,
/// uncertainties only beside their measurement; loads and measurements finite and > 0 (in SI:
/// the unit conversion must not overflow or underflow), uncertainties finite and >= 0.
inline void check_point_table(const datasets::PointTable& t) {
  const std::size_t n = t.load_N.size();
  require(n > 0, "a returned table has at least one point");
  require(!t.contact_radius_m.empty() || !t.compliance_m.empty(), "a measured quantity is present");
  for (const std::vector<double>* v : {&t.contact_radius_m, &t.compliance_m,
                                       &t.contact_radius_uncertainty_m, &t.compliance_uncertainty_m})
    require(v->empty() || v->size() == n, "every array is empty or as long as load_N");
  require(t.contact_radius_uncertainty_m.empty() || !t.contact_radius_m.empty(),
          "contact radius uncertainty only beside the contact radius");
  require(t.compliance_uncertainty_m.empty() || !t.compliance_m.empty(),
          "compliance uncertainty only beside the compliance");
  require(all_finite_positive(t.load_N), "loads are finite and > 0 N");
  require(all_finite_positive(t.contact_radius_m), "contact radii are finite and > 0 m");
  require(all_finite_positive(t.compliance_m), "compliances are finite and > 0 m");
  require(all_finite_non_negative(t.contact_radius_uncertainty_m),
          "contact radius uncertainties are finite and >= 0 m");
  require(all_finite_non_negative(t.compliance_uncertainty_m),
          "compliance uncertainties are finite and >= 0 m");
}

}  // namespace roughsphere::fuzz
