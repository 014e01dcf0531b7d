#include "roughsphere/model/influence_operator.hpp"

#include <cmath>
#include <map>
#include <mutex>

#include "roughsphere/model/constants.hpp"
#include "roughsphere/model/elliptic.hpp"
#include "roughsphere/model/tanh_sinh.hpp"

namespace roughsphere {
namespace {

// Landen kernel t / (x + t) K(k) with k' = dist / (x + t), where dist = |x - t| is passed in so
// that callers can form it exactly next to the singularity.
inline double kernel(double x, double t, double dist) {
  const double sum = x + t;
  if (!(sum > 0.0)) return 0.5 * pi;  // x = t = 0: the limit t/(x+t) K(0) at x = 0 is pi/2
  return t / sum * elliptic_K_from_complement(dist / sum);
}

constexpr double gl_x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                            0.9602898564975363};
constexpr double gl_w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                            0.1012285362903763};

// Adds int_a^b phi(t) kernel dt for the two hat functions of panel [a, b] (lo: 1 at a; hi: 1 at
// b), for a sub-range [c, d] of the panel whose ends may carry the singularity (x == c or x == d).
void add_subpanel(double x, double a, double b, double c, double d, double& lo, double& hi) {
  const double h = b - a;
  const double length = d - c;
  const double gap = x < c ? c - x : (x > d ? x - d : 0.0);
  if (gap > 1.5 * length) {
    const double mid = 0.5 * (c + d), half = 0.5 * length;
    for (int k = 0; k < 4; ++k) {
      for (double sign : {-1.0, 1.0}) {
        const double t = mid + sign * half * gl_x[k];
        const double f = gl_w[k] * half * kernel(x, t, std::abs(x - t));
        lo += f * (b - t) / h;
        hi += f * (t - a) / h;
      }
    }
    return;
  }
  // dist from x, exact when x is an end of [c, d]: (t - c) or (d - t) are supplied exactly.
  auto dist = [&](double t, double from_c, double to_d) {
    if (x == c) return from_c;
    if (x == d) return to_d;
    return std::abs(x - t);
  };
  // Both hat functions on the same nodes: one elliptic kernel evaluation serves the two.
  const QuadraturePair r = integrate_tanh_sinh_pair(
      [&](double t, double from_c, double to_d) {
        const double k = kernel(x, t, dist(t, from_c, to_d));
        return QuadraturePair{k * (to_d + (b - d)) / h, k * (from_c + (c - a)) / h};
      },
      c, d, 1e-13, 12);
  lo += r.first;
  hi += r.second;
}

void add_panel(double x, double a, double b, double& lo, double& hi) {
  if (x > a && x < b) {  // off-grid point inside the panel: split at the singularity
    add_subpanel(x, a, b, a, x, lo, hi);
    add_subpanel(x, a, b, x, b, lo, hi);
  } else {
    add_subpanel(x, a, b, a, b, lo, hi);
  }
}

}  // namespace

Eigen::VectorXd influence_row(const std::vector<double>& nodes, double x) {
  const int n = static_cast<int>(nodes.size());
  Eigen::VectorXd row = Eigen::VectorXd::Zero(n);
  for (int j = 0; j + 1 < n; ++j) add_panel(x, nodes[j], nodes[j + 1], row[j], row[j + 1]);
  return row;
}

InfluenceOperator build_influence_operator(const RadialGridSpec& spec) {
  InfluenceOperator op;
  op.spec = spec;
  op.x = radial_grid_nodes(spec);
  const int n = static_cast<int>(op.x.size());
  op.G.resize(n, n);
  for (int i = 0; i < n; ++i) op.G.row(i) = influence_row(op.x, op.x[i]).transpose();
  // Exact integrals of t phi_j and phi_j over each panel (phi linear, so closed forms).
  op.load = Eigen::VectorXd::Zero(n);
  op.area = Eigen::VectorXd::Zero(n);
  for (int j = 0; j + 1 < n; ++j) {
    const double a = op.x[j], b = op.x[j + 1], h = b - a;
    op.area[j] += 0.5 * h;
    op.area[j + 1] += 0.5 * h;
    op.load[j] += h * (2.0 * a + b) / 6.0;
    op.load[j + 1] += h * (a + 2.0 * b) / 6.0;
  }
  return op;
}

std::shared_ptr<const InfluenceOperator> cached_influence_operator(const RadialGridSpec& spec) {
  struct Entry {
    std::once_flag once;
    std::shared_ptr<const InfluenceOperator> op;
  };
  static std::mutex mutex;
  static std::map<RadialGridSpec, std::shared_ptr<Entry>> cache;
  std::shared_ptr<Entry> entry;
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto& slot = cache[spec];
    if (!slot) slot = std::make_shared<Entry>();
    entry = slot;
  }
  // Built outside the map lock, so different grids build in parallel; call_once makes every
  // other thread wanting this grid wait for the one build.
  std::call_once(entry->once, [&] {
    entry->op = std::make_shared<const InfluenceOperator>(build_influence_operator(spec));
  });
  return entry->op;
}

}  // namespace roughsphere
