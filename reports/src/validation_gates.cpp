#include "roughsphere/reports/validation_gates.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "roughsphere/reports/gates.hpp"
#include "roughsphere/reports/validation_section.hpp"
#include "validation_gate_file.hpp"

namespace roughsphere::reports {
namespace {

[[noreturn]] void file_error(const std::string& path, const toml::value& at, const std::string& what) {
  throw std::runtime_error(toml::format_error(path + ": " + what, at, "here"));
}

std::string percent(double v) { return std::isfinite(v) ? fmt::format("{:.2f} %", 100 * v) : "n/a"; }

bool same_key(const ValidationGateRow& a, const ValidationGateRow& b) {
  return a.model == b.model && a.quantity == b.quantity && a.set == b.set;
}

/// The sets one gate row stands for in this run.
std::vector<std::string> targets(const ValidationGateRow& g, const std::vector<ValidationRow>& rows) {
  if (g.set == "all") return {pooled_measured, pooled_synthetic};
  if (g.set != "*") return {g.set};
  std::vector<std::string> sets;
  for (const ValidationRow& r : rows)
    if (!is_pooled(r.set) && r.model == g.model && r.quantity == g.quantity) sets.push_back(r.set);
  return sets;
}

GateOutcome outcome_of(const ValidationGateRow& g, const std::string& set, const ValidationRow* row,
                       const AllowMissing& allow) {
  GateOutcome o;
  o.kind = "validation";
  o.row.model = g.model;
  o.row.quantity = g.quantity;
  o.row.set = set;
  o.row.origin = g.origin;
  if (!row) {
    if (is_pooled(set) || allow.allows(set, g.quantity)) {
      o.passed = o.skipped = true;
      o.note = is_pooled(set) ? fmt::format("no {} set with {} data through the {} model in this run",
                                            set == pooled_measured ? "measured" : "synthetic",
                                            display_name(g.quantity), g.model)
                              : "set " + set + " is not in this run (allowed by --allow-missing)";
    } else {
      o.note = "set " + set + " has no " + display_name(g.quantity) + " through the " + g.model +
               " model in this run (not in the run, not measured, or the model does not apply)";
    }
    return o;
  }
  const validation::ValidationStatistics& s = row->stats;
  o.synthetic = row->synthetic;
  o.points = s.points;
  o.measured_rms = std::abs(s.mean_E);
  o.limit = validation::coverage_factor * s.u_val;
  if (s.points == 0) {
    o.note = "no point was solved";
    return o;
  }
  const bool fraction_ok = !g.min_fraction_within || s.fraction_within >= *g.min_fraction_within;
  o.passed = s.verdict == validation::Verdict::no_error_established && fraction_ok;
  o.note = fmt::format("mean E {:+.2f} %, 2 u_val {} (u_D {}, u_input {}, u_num {}){}: {}; {} of {} points within "
                       "2 u_val ({:.0f} %{})",
                       100 * s.mean_E, percent(o.limit), percent(s.u_D),
                       s.u_input ? percent(*s.u_input) : "unknown", s.u_num ? percent(*s.u_num) : "unknown",
                       s.complete() ? "" : ", a lower bound", validation::to_string(s.verdict), s.within,
                       s.points, 100 * s.fraction_within,
                       g.min_fraction_within ? fmt::format(", at least {:.0f} % asked", 100 * *g.min_fraction_within)
                                             : "");
  if (s.verdict == validation::Verdict::undetermined && !s.unknown_inputs.empty()) {
    std::string keys;
    for (const std::string& k : s.unknown_inputs) keys += (keys.empty() ? "" : ", ") + k;
    o.note += "; state the uncertainty of " + keys + " in the set's [uncertainty] table";
  }
  return o;
}

}  // namespace

void add_or_replace(std::vector<ValidationGateRow>& rows, const ValidationGateRow& row) {
  for (ValidationGateRow& existing : rows)
    if (same_key(existing, row)) {
      existing = row;
      return;
    }
  rows.push_back(row);
}

GateTarget read_gate_target(const toml::value& g, const std::string& path) {
  GateTarget t;
  t.model = toml::find<std::string>(g, "model");
  static const std::set<std::string> models{"hertz", "compact", "extended", "full", "gt"};
  if (!models.count(t.model))
    file_error(path, g.at("model"), "unknown model '" + t.model + "' (hertz, compact, extended, full, gt)");
  try {
    t.quantity = quantity_from_string(toml::find<std::string>(g, "quantity"));
  } catch (const std::invalid_argument& e) {
    file_error(path, g.at("quantity"), e.what());
  }
  t.set = toml::find<std::string>(g, "set");
  if (t.set.empty()) file_error(path, g.at("set"), "set must name a data set, all-measured, all-synthetic, all or *");
  return t;
}

ValidationGateRow read_validation_gate(const toml::value& g, const std::string& path) {
  static const std::set<std::string> known{"kind", "model", "quantity", "set", "min_fraction_within"};
  for (const auto& [key, value] : g.as_table())
    if (!known.count(key))
      file_error(path, value, "unknown key '" + key + "' in a validation [[gate]] (kind, model, quantity, set, "
                              "min_fraction_within)");
  for (const char* required : {"model", "quantity", "set"}) {
    if (!g.contains(required))
      file_error(path, g, std::string("a validation [[gate]] lacks the required key '") + required + "'");
    if (!g.at(required).is_string()) file_error(path, g.at(required), std::string(required) + " must be a string");
  }
  ValidationGateRow row;
  row.origin = path;
  const GateTarget target = read_gate_target(g, path);
  row.model = target.model;
  row.quantity = target.quantity;
  row.set = target.set;
  if (g.contains("min_fraction_within")) {
    const toml::value& f = g.at("min_fraction_within");
    if (!f.is_floating() && !f.is_integer())
      file_error(path, f, "min_fraction_within must be a number in [0, 1], e.g. 0.9 (not a string)");
    const double v = f.is_integer() ? static_cast<double>(f.as_integer()) : f.as_floating();
    if (!(v >= 0.0 && v <= 1.0)) file_error(path, f, "min_fraction_within must be in [0, 1], e.g. 0.9 for 90 %");
    row.min_fraction_within = v;
  }
  return row;
}

std::vector<GateOutcome> evaluate_validation_gates(const std::vector<ValidationGateRow>& gates,
                                                   const std::vector<ValidationRow>& rows,
                                                   const AllowMissing& allow) {
  std::vector<GateOutcome> out;
  for (const ValidationGateRow& g : gates)
    for (const std::string& set : targets(g, rows))
      out.push_back(outcome_of(g, set, find_validation_row(rows, set, g.model, g.quantity), allow));
  return out;
}

}  // namespace roughsphere::reports
