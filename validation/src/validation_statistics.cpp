#include "roughsphere/validation/validation_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace roughsphere::validation {
namespace {

/// Ranks the inputs (largest first) and gives each its share of the sum of their squares.
std::vector<InputShare> ranked(const std::map<std::string, double>& u_rel) {
  std::vector<InputShare> out;
  double total = 0.0;
  for (const auto& [key, u] : u_rel) {
    out.push_back({key, u, 0.0});
    total += u * u;
  }
  for (InputShare& s : out) s.share = total > 0.0 ? s.u_rel * s.u_rel / total : 0.0;
  std::stable_sort(out.begin(), out.end(), [](const InputShare& a, const InputShare& b) { return a.u_rel > b.u_rel; });
  return out;
}

void finish(ValidationStatistics& s) {
  const double ui = s.u_input.value_or(0.0), un = s.u_num.value_or(0.0);
  s.u_val = std::sqrt(un * un + ui * ui + s.u_D * s.u_D);
  s.low = s.mean_E - coverage_factor * s.u_val;
  s.high = s.mean_E + coverage_factor * s.u_val;
  s.fraction_within = s.points > 0 ? static_cast<double>(s.within) / static_cast<double>(s.points) : 0.0;
  if (s.points == 0)
    s.verdict = Verdict::undetermined;
  else if (std::abs(s.mean_E) <= coverage_factor * s.u_val)
    s.verdict = Verdict::no_error_established;  // a lower bound of u_val already covers E
  else
    s.verdict = s.complete() ? Verdict::error_established : Verdict::undetermined;
}

}  // namespace

std::string to_string(Verdict v) {
  switch (v) {
    case Verdict::no_error_established: return "no model error established";
    case Verdict::error_established: return "model error established";
    case Verdict::undetermined: break;
  }
  return "undetermined (u_input or u_num unknown)";
}

ValidationStatistics validation_statistics(const ModelComparison& c) {
  ValidationStatistics s;
  s.unknown_inputs = c.unknown_inputs;
  double sum_E = 0.0, sum_uD2 = 0.0, sum_num = 0.0;
  bool input_known = true, num_known = true;
  std::map<std::string, double> effect_sum;  // sum_j e_jk / D_j
  for (const PointComparison& p : c.points) {
    if (!p.solved) {
      ++s.failed_points;
      continue;
    }
    ++s.points;
    const double E = p.E_rel();
    sum_E += E;
    sum_uD2 += (p.u_D_m / p.D_m) * (p.u_D_m / p.D_m);
    if (p.u_num_m) sum_num += *p.u_num_m / p.D_m; else num_known = false;
    if (p.u_input_m) {
      for (const InputEffect& e : p.input_effects) effect_sum[e.key] += e.effect_m / p.D_m;
    } else {
      input_known = false;
    }
    if (p.within()) ++s.within;
  }
  if (s.points == 0) {
    s.mean_E = std::numeric_limits<double>::quiet_NaN();
    finish(s);
    return s;
  }
  const double n = static_cast<double>(s.points);
  s.mean_E = sum_E / n;
  s.u_D = std::sqrt(sum_uD2) / n;
  if (num_known) s.u_num = sum_num / n;  // fully correlated: the relative parts average
  std::map<std::string, double> u_rel;
  double u_input2 = 0.0;
  for (const auto& [key, sum] : effect_sum) {
    u_rel[key] = std::abs(sum / n);  // fully correlated per input: its effects average, signed
    u_input2 += u_rel[key] * u_rel[key];
  }
  if (input_known) s.u_input = std::sqrt(u_input2);
  s.inputs = ranked(u_rel);
  finish(s);
  return s;
}

ValidationStatistics pool_statistics(const std::vector<ValidationStatistics>& sets) {
  ValidationStatistics s;
  double N = 0.0;
  for (const ValidationStatistics& t : sets) N += static_cast<double>(t.points);
  bool input_known = true, num_known = true;
  double uD2 = 0.0, ui2 = 0.0, un2 = 0.0, sum_E = 0.0;
  std::map<std::string, double> u_rel2;
  for (const ValidationStatistics& t : sets) {
    s.failed_points += t.failed_points;
    for (const std::string& k : t.unknown_inputs)
      if (std::find(s.unknown_inputs.begin(), s.unknown_inputs.end(), k) == s.unknown_inputs.end())
        s.unknown_inputs.push_back(k);
    if (t.points == 0) continue;
    const double w = static_cast<double>(t.points) / N;  // n_s / N; the sets are independent
    s.points += t.points;
    s.within += t.within;
    sum_E += static_cast<double>(t.points) * t.mean_E;
    uD2 += w * w * t.u_D * t.u_D;
    if (t.u_input) ui2 += w * w * *t.u_input * *t.u_input; else input_known = false;
    if (t.u_num) un2 += w * w * *t.u_num * *t.u_num; else num_known = false;
    for (const InputShare& in : t.inputs) u_rel2[in.key] += w * w * in.u_rel * in.u_rel;
  }
  if (s.points == 0) {
    s.mean_E = std::numeric_limits<double>::quiet_NaN();
    finish(s);
    return s;
  }
  s.mean_E = sum_E / N;
  s.u_D = std::sqrt(uD2);
  if (input_known) s.u_input = std::sqrt(ui2);
  if (num_known) s.u_num = std::sqrt(un2);
  std::map<std::string, double> u_rel;
  for (const auto& [key, v] : u_rel2) u_rel[key] = std::sqrt(v);
  s.inputs = ranked(u_rel);
  finish(s);
  return s;
}

}  // namespace roughsphere::validation
