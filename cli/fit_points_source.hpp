#pragma once
// Where the fit command's points come from, by extension: .csv (fit_points_csv.hpp), or .h5, a
// full-model sweep (schema roughsphere-sweep) or a data-set file (schema roughsphere-datasets).
#include <string>
#include <vector>

#include "roughsphere/fitting/fit_points.hpp"

namespace roughsphere::cli {

/// Loads the points of `path`, keeping only rows of the named sets when `sets` is not empty.
/// Throws OptionError("--data" or "--set", ...) on an unreadable file, an unknown format, or a
/// set that is not in the file.
fitting::FitTable load_fit_points(const std::string& path, const std::vector<std::string>& sets);

}  // namespace roughsphere::cli
