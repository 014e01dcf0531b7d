#include "roughsphere/reports/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace roughsphere::reports {

std::string to_string(Quantity q) {
  return q == Quantity::contact_radius ? "contact_radius" : "compliance";
}

Quantity quantity_from_string(const std::string& name) {
  if (name == "contact_radius") return Quantity::contact_radius;
  if (name == "compliance") return Quantity::compliance;
  throw std::invalid_argument("unknown quantity '" + name +
                              "' (expected contact_radius or compliance)");
}

void compute_statistics(Comparison& c) {
  ErrorStatistics s;
  double sum_sq = 0.0;
  s.alpha_min = s.tau_min = std::numeric_limits<double>::infinity();
  s.alpha_max = s.tau_max = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < c.measured.size(); ++i) {
    s.alpha_min = std::min(s.alpha_min, c.alpha[i]);
    s.alpha_max = std::max(s.alpha_max, c.alpha[i]);
    s.tau_min = std::min(s.tau_min, c.tau[i]);
    s.tau_max = std::max(s.tau_max, c.tau[i]);
    if (!c.solved[i]) {
      ++s.failed_points;
      const bool known = i < c.unsolved_reason.size() && !c.unsolved_reason[i].empty();
      ++s.failed_by_reason[known ? c.unsolved_reason[i] : "unknown"];
      continue;
    }
    const double rel = (c.predicted[i] - c.measured[i]) / c.measured[i];
    sum_sq += rel * rel;
    ++s.points;
    if (std::abs(rel) > s.max_rel) {
      s.max_rel = std::abs(rel);
      s.worst_alpha = c.alpha[i];
    }
  }
  s.rms_rel = s.points > 0 ? std::sqrt(sum_sq / static_cast<double>(s.points))
                           : std::numeric_limits<double>::quiet_NaN();
  if (c.measured.empty()) s.alpha_min = s.alpha_max = s.tau_min = s.tau_max = 0.0;
  c.stats = s;
}

std::string describe_failures(const ErrorStatistics& s) {
  std::string text;
  for (const auto& [reason, count] : s.failed_by_reason)
    text += (text.empty() ? "" : ", ") + std::to_string(count) + " " + reason;
  return text;
}

bool is_pooled(const std::string& set) { return set == pooled_measured || set == pooled_synthetic; }

Comparison pool(const std::vector<Comparison>& rows, const std::string& model, Quantity q,
                bool synthetic) {
  Comparison all;
  all.set = pooled_name(synthetic);
  all.model = model;
  all.quantity = q;
  all.synthetic = synthetic;
  for (const Comparison& r : rows) {
    if (r.model != model || r.quantity != q || is_pooled(r.set) || r.synthetic != synthetic) continue;
    auto append = [](std::vector<double>& to, const std::vector<double>& from) {
      to.insert(to.end(), from.begin(), from.end());
    };
    append(all.alpha, r.alpha);
    append(all.tau, r.tau);
    append(all.load_N, r.load_N);
    append(all.measured, r.measured);
    append(all.predicted, r.predicted);
    append(all.uncertainty, r.uncertainty);
    append(all.hertz_scale, r.hertz_scale);
    all.solved.insert(all.solved.end(), r.solved.begin(), r.solved.end());
    std::vector<std::string> reasons = r.unsolved_reason;
    reasons.resize(r.solved.size());  // a row without reasons pools as "unknown"
    all.unsolved_reason.insert(all.unsolved_reason.end(), reasons.begin(), reasons.end());
  }
  compute_statistics(all);
  return all;
}

}  // namespace roughsphere::reports
