#pragma once
// The normalised radial grid of the full model: nodes 0 = x_0 < ... < x_N = 1 on the domain
// [0, R] (x = r / R), clustered around the expected contact edge, where the pressure falls fastest.
// The grid and everything built on it depend only on this shape, never on a contact: scaling by
// the domain radius R turns them into physical quantities.
#include <vector>

namespace roughsphere {

struct RadialGridSpec {
  int intervals = 64;        ///< N: the grid has N + 1 nodes
  double edge = 0.7;         ///< xi_e: normalised radius the nodes cluster around, in (0, 1]
  double width = 0.1;        ///< normalised half-width of the cluster, > 0
  double concentration = 6;  ///< A: node density at xi_e relative to far away is 1 + A

  bool operator<(const RadialGridSpec& o) const;
};

/// Node positions for a spec: the density of nodes is 1 + A / (1 + ((xi - xi_e) / w)^2), whose
/// cumulative has a closed form (an arctangent), inverted by safeguarded Newton. Throws
/// InvalidInput on a bad spec.
std::vector<double> radial_grid_nodes(const RadialGridSpec& spec);

}  // namespace roughsphere
