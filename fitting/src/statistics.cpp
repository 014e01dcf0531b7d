#include "statistics.hpp"

#include <algorithm>
#include <cmath>

namespace roughsphere::fitting::detail {
namespace {

struct Summary {
  double rms = 0.0, max_abs = 0.0;
  int worst = -1;
  std::optional<double> r_squared;
};

Summary summarize(const std::vector<double>& y, const std::vector<double>& y_hat,
                  const std::vector<int>& points) {
  Summary s;
  double mean = 0.0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  double ss_res = 0.0, ss_tot = 0.0, sum_rel2 = 0.0;
  for (size_t i = 0; i < y.size(); ++i) {
    const double rel = y_hat[i] / y[i] - 1.0;
    sum_rel2 += rel * rel;
    if (std::abs(rel) > s.max_abs || s.worst < 0) {
      s.max_abs = std::abs(rel);
      s.worst = points[i];
    }
    ss_res += (y[i] - y_hat[i]) * (y[i] - y_hat[i]);
    ss_tot += (y[i] - mean) * (y[i] - mean);
  }
  s.rms = std::sqrt(sum_rel2 / static_cast<double>(y.size()));
  if (ss_tot > 0.0) s.r_squared = 1.0 - ss_res / ss_tot;
  return s;
}

}  // namespace

std::vector<QuantityStatistics> quantity_statistics(const std::vector<ResidualTerm>& terms,
                                                    const std::vector<double>& before,
                                                    const std::vector<double>& after) {
  std::vector<QuantityStatistics> out;
  for (Quantity q : {Quantity::P0_ratio, Quantity::a_L_ratio, Quantity::omega_b_edge_ratio,
                     Quantity::kappa_ratio}) {
    std::vector<double> y, b, a;
    std::vector<int> points;
    for (size_t i = 0; i < terms.size(); ++i) {
      if (terms[i].quantity != q) continue;
      y.push_back(terms[i].observed);
      b.push_back(before[i]);
      a.push_back(after[i]);
      points.push_back(terms[i].point);
    }
    if (y.empty()) continue;
    QuantityStatistics s;
    s.quantity = q;
    s.points = static_cast<int>(y.size());
    const Summary sb = summarize(y, b, points), sa = summarize(y, a, points);
    s.rms_rel_before = sb.rms;
    s.max_rel_before = sb.max_abs;
    s.worst_point_before = sb.worst;
    s.r_squared_before = sb.r_squared;
    s.rms_rel_after = sa.rms;
    s.max_rel_after = sa.max_abs;
    s.worst_point_after = sa.worst;
    s.r_squared_after = sa.r_squared;
    out.push_back(s);
  }
  return out;
}

double robust_sigma(std::vector<double> v) {
  if (v.empty()) return 0.0;
  auto median = [](std::vector<double>& x) {
    const size_t mid = x.size() / 2;
    std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(mid), x.end());
    double m = x[mid];
    if (x.size() % 2 == 0) m = 0.5 * (m + *std::max_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(mid)));
    return m;
  };
  const double med = median(v);
  for (double& x : v) x = std::abs(x - med);
  return 1.4826 * median(v);
}

}  // namespace roughsphere::fitting::detail
