#include "roughsphere/datasets/csv_export.hpp"

#include <sstream>
#include <utility>

#include "roughsphere/datasets/number_format.hpp"

namespace roughsphere::datasets {

std::string to_points_csv(const DataSet& set, const std::string& comment) {
  std::string out;
  std::istringstream lines(comment);
  for (std::string l; std::getline(lines, l);) out += "# " + l + "\n";

  std::vector<std::pair<std::string, const std::vector<double>*>> columns{{"load [N]", &set.load_N}};
  if (set.has_contact_radius()) columns.emplace_back("contact_radius [m]", &set.contact_radius_m);
  if (!set.contact_radius_uncertainty_m.empty())
    columns.emplace_back("contact_radius_uncertainty [m]", &set.contact_radius_uncertainty_m);
  if (set.has_compliance()) columns.emplace_back("compliance [m]", &set.compliance_m);
  if (!set.compliance_uncertainty_m.empty())
    columns.emplace_back("compliance_uncertainty [m]", &set.compliance_uncertainty_m);

  for (std::size_t c = 0; c < columns.size(); ++c) out += (c ? "," : "") + columns[c].first;
  out += "\n";
  for (std::size_t i = 0; i < set.size(); ++i) {
    for (std::size_t c = 0; c < columns.size(); ++c)
      out += (c ? "," : "") + shortest_repr(columns[c].second->at(i));
    out += "\n";
  }
  return out;
}

}  // namespace roughsphere::datasets
