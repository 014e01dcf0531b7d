#pragma once
// A CSV table of fit points (the fit command's data source until the HDF5 store is merged).
//
// Format: '#' starts a comment line; blank lines are skipped; the first other line is the header.
// Columns (any order, each at most once; unknown names are an error, so a typo loses no data):
//   set                  name of the data set the row belongs to (text; optional)
//   alpha, tau           the dimensionless groups of Eqs. 4 and 16
//   P0_ratio, a_L_ratio, omega_b_edge_ratio, kappa_ratio   observed quantities (dimensionless)
//   rel_uncertainty      relative standard uncertainty of the row's observations (a fraction)
// An empty cell is "not known"; every other cell must be a finite number. Fields are not quoted.
#include <istream>
#include <string>

#include "roughsphere/fitting/fit_points.hpp"

namespace roughsphere::cli {

/// Reads the table; `name` is used in messages ("data.csv line 7, column alpha: ..."). Throws
/// OptionError(option, ...) on a malformed table.
fitting::FitTable read_fit_points_csv(std::istream& in, const std::string& name,
                                      const std::string& option = "--data");

}  // namespace roughsphere::cli
