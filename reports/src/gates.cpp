#include "roughsphere/reports/gates.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <toml.hpp>

#include "roughsphere/datasets/toml_text.hpp"
#include "roughsphere/datasets/input_file.hpp"

namespace roughsphere::reports {

double paper_bound(Quantity q) {
  return q == Quantity::contact_radius ? paper_rms_contact_radius : paper_rms_compliance;
}

GateTable default_gates() {
  GateTable t;
  for (Quantity q : {Quantity::contact_radius, Quantity::compliance})
    for (const char* set : {"*", pooled_measured, pooled_synthetic}) {
      GateRow row;
      row.quantity = q;
      row.set = set;
      row.max_rms = paper_bound(q);
      t.rows.push_back(row);
    }
  return t;
}

namespace {

bool same_key(const GateRow& a, const GateRow& b) {
  return a.model == b.model && a.quantity == b.quantity && a.set == b.set;
}

[[noreturn]] void file_error(const std::string& path, const toml::value& at, const std::string& what) {
  throw std::runtime_error(toml::format_error(path + ": " + what, at, "here"));
}

double number_of(const toml::value& v) {
  return v.is_integer() ? static_cast<double>(v.as_integer()) : toml::get<double>(v);
}

std::string percent(double v) { return std::isfinite(v) ? fmt::format("{:.2f} %", 100 * v) : "n/a"; }

}  // namespace

void add_or_replace(GateTable& table, const GateRow& row) {
  for (GateRow& existing : table.rows)
    if (same_key(existing, row)) {
      existing = row;
      return;
    }
  table.rows.push_back(row);
}

GateTable read_gates_file(const std::string& path, const BaselineMargin& margin) {
  const std::string text = datasets::read_input_file(path);
  toml::value file;
  try {
    file = datasets::parse_toml_text(text, path);
  } catch (const datasets::TomlTextError& e) {
    const std::string where = e.line() > 0 ? path + ":" + std::to_string(e.line()) : path;
    const bool other = e.kind() == datasets::TomlTextError::Kind::other;
    throw std::runtime_error(where + (other ? ": not a valid TOML file: " : ": ") + e.what());
  }
  GateTable out;
  out.margin = margin;
  for (const auto& [key, value] : file.as_table()) {
    if (key != "gate" && key != "baseline")
      file_error(path, value, "unknown key '" + key + "' (expected [[gate]] or [baseline])");
  }
  if (file.contains("baseline")) {
    const toml::value& b = file.at("baseline");
    if (!b.is_table()) file_error(path, b, "[baseline] must be a table");
    for (const auto& [key, value] : b.as_table()) {
      if (key != "relative_margin" && key != "absolute_margin")
        file_error(path, value, "unknown key '" + key + "' in [baseline]");
      if (!value.is_floating() && !value.is_integer())
        file_error(path, value, key + " must be a number in [0, 1), e.g. 0.05 (not a string)");
      const double v = number_of(value);
      if (!(v >= 0.0 && v < 1.0)) file_error(path, value, key + " must be in [0, 1)");
      (key == "relative_margin" ? out.margin.relative : out.margin.absolute) = v;
      out.margin_origin = path;
    }
  }
  if (!file.contains("gate")) return out;
  if (!file.at("gate").is_array()) file_error(path, file.at("gate"), "gates must be [[gate]] tables");
  for (const toml::value& g : file.at("gate").as_array()) {
    if (!g.is_table()) file_error(path, g, "gates must be [[gate]] tables");
    static const std::set<std::string> known{"model", "quantity", "set", "max_rms", "reason"};
    for (const auto& [key, value] : g.as_table())
      if (!known.count(key)) file_error(path, value, "unknown key '" + key + "' in [[gate]]");
    for (const char* required : {"model", "quantity", "set", "max_rms"})
      if (!g.contains(required))
        file_error(path, g, std::string("[[gate]] lacks the required key '") + required + "'");
    // Types checked here: toml11's own type_error is not a message for a user (and was exit 4).
    for (const char* key : {"model", "quantity", "set", "reason"})
      if (g.contains(key) && !g.at(key).is_string())
        file_error(path, g.at(key), std::string(key) + " must be a string");
    if (!g.at("max_rms").is_floating() && !g.at("max_rms").is_integer())
      file_error(path, g.at("max_rms"),
                 "max_rms must be a number, a fraction such as 0.095 for 9.5 % (not a string)");
    GateRow row;
    row.origin = path;
    row.model = toml::find<std::string>(g, "model");
    static const std::set<std::string> models{"hertz", "compact", "extended", "full", "gt"};
    if (!models.count(row.model))
      file_error(path, g.at("model"), "unknown model '" + row.model + "' (hertz, compact, full, gt)");
    try {
      row.quantity = quantity_from_string(toml::find<std::string>(g, "quantity"));
    } catch (const std::invalid_argument& e) {
      file_error(path, g.at("quantity"), e.what());
    }
    row.set = toml::find<std::string>(g, "set");
    if (row.set.empty()) file_error(path, g.at("set"), "set must name a data set, all-measured, all-synthetic, all or *");
    const toml::value& bound = g.at("max_rms");
    row.max_rms = number_of(bound);
    if (!(row.max_rms > 0.0 && row.max_rms < 10.0))
      file_error(path, bound, "max_rms must be a fraction in (0, 10), e.g. 0.062 for 6.2 %");
    if (g.contains("reason")) row.reason = toml::find<std::string>(g, "reason");
    if (row.known_departure() && row.reason.empty())
      file_error(path, g, "max_rms is looser than the paper's bound: give the reason");
    add_or_replace(out, row);
  }
  return out;
}

GateTable merge_gates_file(const GateTable& base, const std::string& path) {
  const GateTable file = read_gates_file(path, base.margin);
  GateTable out = base;
  for (const GateRow& row : file.rows) add_or_replace(out, row);
  out.margin = file.margin;
  if (file.margin_origin != "the defaults") out.margin_origin = file.margin_origin;
  return out;
}

std::string baseline_key(const std::string& set, const std::string& model, Quantity q) {
  return set + "/" + model + "/" + to_string(q);
}

BaselineRms read_baseline(const std::string& path, std::vector<std::string>* notes) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(datasets::read_input_file(path));
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": not a valid summary.json: " + e.what());
  }
  if (!j.is_object() || !j.contains("comparisons") || !j["comparisons"].is_array())
    throw std::runtime_error(path + ": not a roughsphere summary.json (no 'comparisons' array)");
  if (j["comparisons"].empty())
    throw std::runtime_error(path + ": the baseline has no comparisons, so there is nothing to compare "
                                    "against; save summary.json from a report that ran data sets");
  // The kind of an older report's pooled "all" rows, from its list of sets.
  std::size_t synthetic_sets = 0, measured_sets = 0;
  if (j.contains("sets") && j["sets"].is_array())
    for (const auto& s : j["sets"])
      (s.is_object() && s.value("synthetic", false) ? synthetic_sets : measured_sets)++;
  BaselineRms out;
  bool dropped_mixed = false;
  try {
    for (const auto& c : j["comparisons"]) {
      if (!c.contains("rms_rel") || !c["rms_rel"].is_number()) continue;
      std::string set = c.at("set").get<std::string>();
      bool synthetic = c.value("synthetic", true);
      if (set == "all") {
        if (synthetic_sets > 0 && measured_sets == 0) {
          set = pooled_synthetic, synthetic = true;
        } else if (measured_sets > 0 && synthetic_sets == 0) {
          set = pooled_measured, synthetic = false;
        } else {
          dropped_mixed = true;
          continue;
        }
      }
      BaselineRow row{c["rms_rel"].get<double>(), synthetic, {}, std::nullopt, std::nullopt};
      // summary.json's "points" are the solved points, "failed_points" those that did not solve.
      if (c.contains("points") && c["points"].is_number_unsigned()) {
        row.solved = c["points"].get<std::size_t>();
        const std::size_t failed =
            c.contains("failed_points") && c["failed_points"].is_number_unsigned() ? c["failed_points"].get<std::size_t>() : 0;
        row.points = *row.solved + failed;
      }
      out[baseline_key(set, c.at("model").get<std::string>(),
                       quantity_from_string(c.at("quantity").get<std::string>()))] = row;
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": a row of 'comparisons' is not a roughsphere comparison: " + e.what());
  }
  // The members of each pooled row: the per-set rows of the same model, quantity and kind.
  for (auto& [key, row] : out) {
    const auto first = key.find('/');
    if (!is_pooled(key.substr(0, first))) continue;
    const std::string rest = key.substr(first);  // "/model/quantity"
    for (const auto& [other, per_set] : out) {
      const auto at = other.find('/');
      if (!is_pooled(other.substr(0, at)) && other.substr(at) == rest && per_set.synthetic == row.synthetic)
        row.members.push_back(other.substr(0, at));
    }
  }
  if (dropped_mixed && notes)
    notes->push_back(path + ": its pooled 'all' rows mix measured and synthetic sets and are not compared "
                            "(this version pools all-measured and all-synthetic apart); save a new baseline");
  if (out.empty())
    throw std::runtime_error(path + ": the baseline has no comparison with an RMS to compare against");
  return out;
}

bool AllowMissing::allows(const std::string& set, Quantity q) const {
  for (const std::string& e : entries)
    if (e == set || e == set + "/" + to_string(q)) return true;
  return false;
}

void check_allow_missing_entry(const std::string& entry) {
  const auto slash = entry.find('/');
  if (entry.empty() || slash == 0)
    throw std::invalid_argument("'" + entry + "' names no set (expected SET or SET/QUANTITY)");
  if (slash != std::string::npos) {
    const std::string q = entry.substr(slash + 1);
    if (q != "contact_radius" && q != "compliance")
      throw std::invalid_argument("'" + entry + "': the quantity '" + q +
                                  "' is not contact_radius or compliance (expected SET or SET/QUANTITY)");
  }
}

std::string describe(const GateOutcome& g) {
  const std::string kind = g.synthetic ? std::string(" (") + kind_word(*g.synthetic) + ")" : "";
  std::string line = fmt::format("{} {} set {}{}: ", g.row.model, to_string(g.row.quantity), g.row.set, kind);
  if (g.kind == "baseline") {
    if (g.baseline_rms && g.points > 0)
      line += fmt::format("baseline RMS {}, new RMS {}, limit {} (margin {:g} % of the baseline + {:g} "
                          "percentage points)",
                          percent(*g.baseline_rms), percent(g.measured_rms), percent(g.limit),
                          100 * g.margin.relative, 100 * g.margin.absolute);
    else
      line += fmt::format("baseline RMS {}, new RMS n/a", g.baseline_rms ? percent(*g.baseline_rms) : "n/a");
  } else if (g.points > 0) {
    line += fmt::format("RMS {} {} limit {} over {} points", percent(g.measured_rms),
                        g.passed ? "<=" : ">", percent(g.limit), g.points);
  } else {
    line += fmt::format("limit {}", percent(g.limit));
  }
  if (!g.note.empty()) line += "; " + g.note;
  if (!g.passed) line += "; gate from " + g.row.origin;
  return line;
}

namespace {

const Comparison* find_row(const std::vector<Comparison>& rows, const std::string& set, const std::string& model,
                           Quantity q) {
  for (const Comparison& c : rows)
    if (c.set == set && c.model == model && c.quantity == q) return &c;
  return nullptr;
}

/// Why a named set has nothing to gate for (model, quantity), in words.
std::string why_missing(const std::vector<Comparison>& rows, const std::string& set, const std::string& model,
                        Quantity q) {
  const auto has = [&](auto&& pred) { return std::any_of(rows.begin(), rows.end(), pred); };
  const std::string what = q == Quantity::contact_radius ? "contact radius" : "compliance";
  if (is_pooled(set))
    return fmt::format("no {} set with {} data in this run", set == pooled_measured ? "measured" : "synthetic", what);
  if (!has([&](const Comparison& c) { return c.set == set; })) return "set " + set + " is not in this run";
  if (!has([&](const Comparison& c) { return c.set == set && c.quantity == q; }))
    return "set " + set + " has no " + what + " data";
  return "set " + set + " was not run through the " + model + " model (it gives no " +
         (model == "gt" ? std::string("mu") : std::string("microhardness")) + ")";
}

std::string allow_hint(const std::string& set, Quantity q) {
  return "pass --allow-missing " + set + " (or " + set + "/" + to_string(q) + ") if that is intended";
}

}  // namespace

std::vector<GateOutcome> evaluate_gates(const GateTable& gates, const std::vector<Comparison>& comparisons,
                                        const BaselineRms* baseline, const AllowMissing& allow) {
  // Expand "*" into one row per set that has the quantity and "all" into the two pooled rows;
  // explicit rows win over expanded ones.
  std::vector<GateRow> rows;
  auto add = [&rows](const GateRow& r) {
    for (GateRow& existing : rows)
      if (same_key(existing, r)) {
        existing = r;
        return;
      }
    rows.push_back(r);
  };
  for (const GateRow& g : gates.rows) {
    if (g.set != "*") continue;
    for (const Comparison& c : comparisons)
      if (!is_pooled(c.set) && c.model == g.model && c.quantity == g.quantity) {
        GateRow r = g;
        r.set = c.set;
        add(r);
      }
  }
  for (const GateRow& g : gates.rows) {
    if (g.set != "all") continue;
    for (const char* pooled : {pooled_measured, pooled_synthetic}) {
      GateRow r = g;
      r.set = pooled;
      add(r);
    }
  }
  for (const GateRow& g : gates.rows)
    if (g.set != "*" && g.set != "all") add(g);

  std::vector<GateOutcome> out;
  for (const GateRow& r : rows) {
    GateOutcome o;
    o.kind = "bound";
    o.row = r;
    o.limit = r.max_rms;
    const Comparison* match = find_row(comparisons, r.set, r.model, r.quantity);
    if (match) o.synthetic = match->synthetic;
    if (is_pooled(r.set)) o.synthetic = r.set == pooled_synthetic;
    if (!match) {
      o.note = why_missing(comparisons, r.set, r.model, r.quantity);
      // A pooled row with no set of that kind has nothing to gate; a named set that has gone
      // missing is a failure: the data the gate guards is not there.
      o.skipped = is_pooled(r.set) || allow.allows(r.set, r.quantity);
      o.passed = o.skipped;
      if (!is_pooled(r.set))
        o.note += o.skipped ? " (allowed by --allow-missing)" : "; " + allow_hint(r.set, r.quantity);
      out.push_back(o);
      continue;
    }
    if (match->stats.points == 0) {
      o.note = "no point could be solved (" + describe_failures(match->stats) + ")";
      out.push_back(o);
      continue;
    }
    o.points = match->stats.points;
    o.measured_rms = match->stats.rms_rel;
    o.passed = std::isfinite(o.measured_rms) && o.measured_rms <= o.limit && match->stats.failed_points == 0;
    if (match->stats.failed_points > 0)
      o.note = std::to_string(match->stats.failed_points) + " point(s) could not be solved (" +
               describe_failures(match->stats) + ")";
    out.push_back(o);
  }

  if (baseline) {
    for (const auto& [key, earlier] : *baseline) {
      // key is set/model/quantity; set names hold no '/'.
      const auto first = key.find('/'), last = key.rfind('/');
      GateOutcome o;
      o.kind = "baseline";
      o.row.set = key.substr(0, first);
      o.row.model = key.substr(first + 1, last - first - 1);
      o.row.quantity = quantity_from_string(key.substr(last + 1));
      o.row.origin = "the baseline";
      o.synthetic = earlier.synthetic;
      o.baseline_rms = earlier.rms_rel;
      o.margin = gates.margin;
      o.limit = earlier.rms_rel * (1.0 + gates.margin.relative) + gates.margin.absolute;
      o.row.max_rms = o.limit;
      const Comparison* c = find_row(comparisons, o.row.set, o.row.model, o.row.quantity);
      if (!c || c->stats.points == 0) {
        o.note = c ? "no point could be solved (" + describe_failures(c->stats) + ")"
                   : why_missing(comparisons, o.row.set, o.row.model, o.row.quantity);
        o.skipped = allow.allows(o.row.set, o.row.quantity);
        o.passed = o.skipped;
        o.note += o.skipped ? " (allowed by --allow-missing)" : "; " + allow_hint(o.row.set, o.row.quantity);
        out.push_back(o);
        continue;
      }
      if (is_pooled(o.row.set)) {
        // A pool of other sets is another number: compare it only when it pools the same sets.
        std::vector<std::string> now;
        for (const Comparison& m : comparisons)
          if (!is_pooled(m.set) && m.model == o.row.model && m.quantity == o.row.quantity &&
              m.synthetic == c->synthetic && m.stats.points > 0)
            now.push_back(m.set);
        std::vector<std::string> before = earlier.members, missing, added;
        std::sort(now.begin(), now.end());
        std::sort(before.begin(), before.end());
        std::set_difference(before.begin(), before.end(), now.begin(), now.end(), std::back_inserter(missing));
        std::set_difference(now.begin(), now.end(), before.begin(), before.end(), std::back_inserter(added));
        if (!missing.empty() || !added.empty()) {
          auto list = [](const std::vector<std::string>& v) {
            std::string t;
            for (const std::string& s : v) t += (t.empty() ? "" : ", ") + s;
            return t;
          };
          o.measured_rms = c->stats.rms_rel;
          o.skipped = o.passed = true;
          o.note = "not compared: this run pools other sets than the baseline (" +
                   (missing.empty() ? "" : "missing: " + list(missing)) +
                   (!missing.empty() && !added.empty() ? "; " : "") + (added.empty() ? "" : "new: " + list(added)) +
                   "); the per-set rows are compared";
          out.push_back(o);
          continue;
        }
      }
      o.synthetic = c->synthetic;
      o.measured_rms = c->stats.rms_rel;
      o.points = c->stats.points;
      o.total_points = c->stats.points + c->stats.failed_points;
      o.baseline_points = earlier.points;
      o.baseline_solved = earlier.solved;
      o.passed = std::isfinite(o.measured_rms) && o.measured_rms <= o.limit;
      // Fewer points, or fewer solved ones, than the baseline: the RMS is over less data than
      // the baseline vouched for (3 of 5 points no longer solving can leave the RMS unchanged).
      std::string counts;
      auto add_part = [&counts](const std::string& part) { counts += (counts.empty() ? "" : "; ") + part; };
      const bool fewer_points = earlier.points && o.total_points < *earlier.points;
      const bool fewer_solved = earlier.solved && o.points < *earlier.solved;
      if (fewer_points) add_part(fmt::format("points: baseline {}, new {}", *earlier.points, o.total_points));
      // The solved count too, unless the points gone explain it (5 rows deleted, none unsolved).
      if (fewer_solved && (!fewer_points || *earlier.solved - o.points > *earlier.points - o.total_points))
        add_part(fmt::format("solved points: baseline {}, new {}", *earlier.solved, o.points));
      const bool fewer = fewer_points || fewer_solved;
      if (c->stats.failed_points > 0) add_part("unsolved now: " + describe_failures(c->stats));
      if (fewer && allow.allows(o.row.set, o.row.quantity)) {
        counts += " (allowed by --allow-missing)";
      } else if (fewer) {
        o.passed = false;
        counts += "; " + allow_hint(o.row.set, o.row.quantity);
      }
      o.note = counts;
      out.push_back(o);
    }
  }
  return out;
}

}  // namespace roughsphere::reports
