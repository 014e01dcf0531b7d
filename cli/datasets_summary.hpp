#pragma once
// What `roughsphere datasets list` and `show` print: a set's provenance, size and the range of
// the dimensionless groups alpha (Eq. 4) and tau (Eq. 16) its points cover, as text or JSON.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "roughsphere/datasets/store.hpp"

namespace roughsphere::cli {

nlohmann::json set_summary_json(const datasets::DataSet& set);   ///< list: one set
nlohmann::json set_details_json(const datasets::DataSet& set, const std::string& file);  ///< show
std::string set_summary_line(const datasets::DataSet& set);      ///< list: one line
std::string set_details_text(const datasets::DataSet& set, const std::string& file);  ///< show

}  // namespace roughsphere::cli
