#pragma once
// Parsing of one sweep axis: "log:LO:HI:N" (N log-spaced values), "lin:LO:HI:N" (linear), or a
// comma list "a,b,c". Errors name the option.
#include <string>
#include <vector>

namespace roughsphere::cli {

std::vector<double> parse_grid_axis(const std::string& option, const std::string& text);

}  // namespace roughsphere::cli
