#pragma once
// Export of a data set's points to a table CSV that `read_points_csv` reads back to the same
// doubles: SI units in the header, shortest round-trip numbers.
#include <string>

#include "roughsphere/datasets/dataset.hpp"

namespace roughsphere::datasets {

/// "# comment lines\nload [N],contact_radius [m],...\n1,0.0001,...\n". `comment` (may be empty,
/// may hold several lines) is written as '#' lines before the header.
std::string to_points_csv(const DataSet& set, const std::string& comment);

}  // namespace roughsphere::datasets
