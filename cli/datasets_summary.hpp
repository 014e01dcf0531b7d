#pragma once
// What `roughsphere datasets list` and `show` print: a set's provenance, size and the range of
// the dimensionless groups alpha (Eq. 4) and tau (Eq. 16) its points cover, as text or JSON.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "roughsphere/datasets/store.hpp"

namespace roughsphere::cli {

struct PointGroups {
  double a_H_m = 0.0;  ///< Hertz contact radius (m)
  double alpha = 0.0;  ///< sigma rho / a_H^2 (dimensionless)
  double tau = 0.0;    ///< rho / a_H (dimensionless)
};

/// Hertz radius, alpha and tau of every point (roughsphere::hertz, groups_of). Throws InvalidInput
/// when the set's parameters are outside what the model accepts.
std::vector<PointGroups> point_groups(const datasets::DataSet& set);

nlohmann::json set_summary_json(const datasets::DataSet& set);   ///< list: one set
nlohmann::json set_details_json(const datasets::DataSet& set, const std::string& file);  ///< show
std::string set_summary_line(const datasets::DataSet& set);      ///< list: one line
std::string set_details_text(const datasets::DataSet& set, const std::string& file);  ///< show

}  // namespace roughsphere::cli
