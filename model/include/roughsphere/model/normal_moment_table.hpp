#pragma once
// The table behind normal_moment_3_2 (normal_moments.hpp): G = F_{3/2} s(h) and its first two
// derivatives at h = lo + i step, s = e^{h^2/2} for h > 0 and 1 for h <= 0. Building it by
// quadrature takes about 70 ms (350 ms on a loaded machine), the whole cost of a process's first
// Greenwood-Tripp solve, so the values are shipped in model/src/normal_moment_3_2_table.inc,
// written by scripts/generate_normal_moment_table.sh from normal_moment_node_by_quadrature and
// checked against it by tests/model/test_normal_moment_table.cpp.
#include <cstddef>

namespace roughsphere {

inline constexpr double normal_moment_table_lo = -8.0;
inline constexpr double normal_moment_table_hi = 37.0;
inline constexpr double normal_moment_table_step = 1.0 / 32.0;
inline constexpr std::size_t normal_moment_table_size = 1441;  // (hi - lo) / step + 1

struct NormalMomentNode {
  double g, dg, d2g;
};

/// Node i computed by tanh-sinh quadrature (scaled_normal_moment_quadrature): the reference.
NormalMomentNode normal_moment_node_by_quadrature(std::size_t i);

/// The shipped table, normal_moment_table_size nodes.
const NormalMomentNode* shipped_normal_moment_table();

}  // namespace roughsphere
