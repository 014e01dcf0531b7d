#include "roughsphere/reports/validation_section.hpp"

#include <fmt/format.h>

#include <cmath>

#include "roughsphere/reports/comparison.hpp"
#include "roughsphere/reports/writers.hpp"

namespace roughsphere::reports {
namespace {

using validation::ValidationStatistics;

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }
nlohmann::json optional_number(const std::optional<double>& v) { return v ? number(*v) : nlohmann::json(); }

std::string percent(double v) { return std::isfinite(v) ? fmt::format("{:.2f} %", 100 * v) : "n/a"; }

std::string join(const std::vector<std::string>& keys) {
  std::string s;
  for (const std::string& k : keys) s += (s.empty() ? "" : ", ") + k;
  return s;
}

/// "unknown (not stated: sigma, m)" or the value in percent.
std::string u_input_text(const ValidationStatistics& s) {
  if (s.u_input) return percent(*s.u_input);
  return s.unknown_inputs.empty() ? "unknown" : "unknown (not stated: " + join(s.unknown_inputs) + ")";
}
std::string u_num_text(const ValidationStatistics& s) { return s.u_num ? percent(*s.u_num) : "unknown"; }

std::string row_label(const ValidationRow& r) {
  return r.set + (r.synthetic ? " (synthetic)" : " (measured)");
}

/// The cells of one row: label, model, quantity, n, mean E, u_D, u_input, u_num, u_val, interval,
/// fraction within, verdict.
std::vector<std::string> cells(const ValidationRow& r) {
  const ValidationStatistics& s = r.stats;
  return {row_label(r), r.model, to_string(r.quantity),
          s.failed_points ? fmt::format("{} ({} failed)", s.points, s.failed_points) : fmt::format("{}", s.points),
          percent(s.mean_E), percent(s.u_D), u_input_text(s), u_num_text(s),
          percent(s.u_val) + (s.complete() ? "" : " (lower bound)"),
          fmt::format("[{}, {}]", percent(s.low), percent(s.high)),
          fmt::format("{}/{} ({:.0f} %)", s.within, s.points, 100 * s.fraction_within),
          validation::to_string(s.verdict)};
}

const char* const headers[] = {"set", "model", "quantity", "points", "mean E / D", "u_D", "u_input",
                               "u_num", "u_val", "delta_model in E +- 2 u_val", "|E| <= 2 u_val",
                               "verdict"};

const char* const explanation =
    "E = S - D per point, relative to the datum D; of the set's mean E, u_val = sqrt(u_num^2 + "
    "u_input^2 + u_D^2 / n): u_num (the full model's grid convergence, GCI / 1.15; 0 for the closed "
    "forms) and u_input (the set's [uncertainty] table, first-order propagation) are fully "
    "correlated across a set's points, the readings' u_D independent; pooled rows combine their "
    "sets as independent. The model error delta_model lies in mean E +- 2 u_val (ASME V&V 20-2009); "
    "a model error is established when |mean E| > 2 u_val. Where a set does not state an input's "
    "uncertainty, u_input is unknown (nothing is invented) and u_val is a lower bound.";

}  // namespace

ValidationRow validation_row(validation::ModelComparison comparison) {
  ValidationRow r;
  r.set = comparison.set;
  r.model = comparison.model;
  r.quantity = comparison.quantity;
  r.synthetic = comparison.synthetic;
  r.stats = validation::validation_statistics(comparison);
  r.points = std::move(comparison.points);
  return r;
}

ValidationRow pool_validation(const std::vector<ValidationRow>& rows, const std::string& model,
                              validation::Quantity quantity, bool synthetic) {
  ValidationRow r;
  r.set = pooled_name(synthetic);
  r.model = model;
  r.quantity = quantity;
  r.synthetic = synthetic;
  std::vector<ValidationStatistics> sets;
  for (const ValidationRow& row : rows)
    if (!is_pooled(row.set) && row.model == model && row.quantity == quantity && row.synthetic == synthetic)
      sets.push_back(row.stats);
  r.stats = validation::pool_statistics(sets);
  return r;
}

const ValidationRow* find_validation_row(const std::vector<ValidationRow>& rows, const std::string& set,
                                         const std::string& model, validation::Quantity quantity) {
  for (const ValidationRow& r : rows)
    if (r.set == set && r.model == model && r.quantity == quantity) return &r;
  return nullptr;
}

nlohmann::json validation_json(const std::vector<ValidationRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const ValidationRow& r : rows) {
    const ValidationStatistics& s = r.stats;
    nlohmann::json inputs = nlohmann::json::array();
    for (const validation::InputShare& in : s.inputs)
      inputs.push_back({{"input", in.key}, {"u_rel", in.u_rel}, {"share", in.share}});
    nlohmann::json points = nlohmann::json::array();
    for (const validation::PointComparison& p : r.points) {
      auto rel = [&](const std::optional<double>& u) { return u ? number(*u / p.D_m) : nlohmann::json(); };
      points.push_back({{"load_N", p.load_N}, {"D_m", p.D_m}, {"S_m", number(p.S_m)}, {"solved", p.solved},
                        {"E_rel", p.solved ? number(p.E_rel()) : nlohmann::json()},
                        {"u_D_rel", p.u_D_m / p.D_m}, {"u_input_rel", rel(p.u_input_m)},
                        {"u_num_rel", rel(p.u_num_m)}, {"u_val_rel", p.u_val_m() / p.D_m},
                        {"u_val_complete", p.u_val_complete()},
                        {"within", p.within()}});
    }
    out.push_back({{"set", r.set}, {"model", r.model}, {"quantity", to_string(r.quantity)},
                   {"synthetic", r.synthetic}, {"points", s.points}, {"failed_points", s.failed_points},
                   {"mean_E_rel", number(s.mean_E)}, {"u_D_rel", number(s.u_D)},
                   {"u_input_rel", optional_number(s.u_input)}, {"u_num_rel", optional_number(s.u_num)},
                   {"u_val_rel", number(s.u_val)}, {"u_val_complete", s.complete()},
                   {"unknown_inputs", s.unknown_inputs},
                   {"delta_model_interval", {number(s.low), number(s.high)}},
                   {"within", s.within}, {"fraction_within", s.fraction_within},
                   {"verdict", validation::to_string(s.verdict)},
                   {"model_error_established", s.verdict == validation::Verdict::error_established},
                   {"inputs", inputs}, {"per_point", points}});
  }
  return out;
}

std::string validation_markdown(const std::vector<ValidationRow>& rows) {
  if (rows.empty()) return "";
  std::string md = "\n## Validation against uncertainty (ASME V&V 20)\n\n" + std::string(explanation) + "\n\n|";
  for (const char* h : headers) md += fmt::format(" {} |", h);
  md += "\n|";
  for (std::size_t i = 0; i < std::size(headers); ++i) md += " --- |";
  md += "\n";
  for (const ValidationRow& r : rows) {
    md += "|";
    for (const std::string& c : cells(r)) md += " " + c + " |";
    md += "\n";
  }
  md += "\n## What dominates u_input\n\nPer set, model and quantity, each input's part of u_input of "
        "the mean E (relative) and its share of u_input^2, largest first: what to measure better.\n\n"
        "| set | model | quantity | input | u (relative) | share of u_input^2 |\n"
        "| --- | --- | --- | --- | --- | --- |\n";
  std::size_t listed = 0;
  for (const ValidationRow& r : rows)
    for (const validation::InputShare& in : r.stats.inputs) {
      md += fmt::format("| {} | {} | {} | {} | {} | {:.1f} % |\n", row_label(r), r.model, to_string(r.quantity),
                        in.key, percent(in.u_rel), 100 * in.share);
      ++listed;
    }
  if (listed == 0) md += "| (no set states a non-zero input uncertainty) | | | | | |\n";
  return md;
}

std::string validation_html(const std::vector<ValidationRow>& rows) {
  if (rows.empty()) return "";
  std::string h = "<h2>Validation against uncertainty (ASME V&amp;V 20)</h2>\n<p>" + xml_escape(explanation) +
                  "</p>\n<table><tr>";
  for (const char* c : headers) h += "<th>" + xml_escape(c) + "</th>";
  h += "</tr>\n";
  for (const ValidationRow& r : rows) {
    h += "<tr>";
    for (const std::string& c : cells(r)) h += "<td>" + xml_escape(c) + "</td>";
    h += "</tr>\n";
  }
  return h + "</table>\n";
}

std::string validation_csv(const std::vector<ValidationRow>& rows) {
  auto cell = [](const std::optional<double>& v) { return v ? fmt::format("{:.17g}", *v) : std::string(); };
  std::string csv = "set,kind,model,quantity,load_N,D_m,S_m,E_rel,u_D_rel,u_input_rel,u_num_rel,u_val_rel,within\n";
  for (const ValidationRow& r : rows)
    for (const validation::PointComparison& p : r.points) {
      const double u_val = p.u_val_m() / p.D_m;
      const auto rel = [&](const std::optional<double>& u) { return u ? std::optional<double>(*u / p.D_m) : std::nullopt; };
      csv += fmt::format("{},{},{},{},{:.17g},{:.17g},{},{},{:.17g},{},{},{:.17g},{}\n", r.set, kind_word(r.synthetic),
                         r.model, to_string(r.quantity), p.load_N, p.D_m,
                         p.solved ? fmt::format("{:.17g}", p.S_m) : "",
                         p.solved ? fmt::format("{:.17g}", p.E_rel()) : "", p.u_D_m / p.D_m,
                         cell(rel(p.u_input_m)), cell(rel(p.u_num_m)), u_val,
                         p.within() ? 1 : 0);
    }
  return csv;
}

}  // namespace roughsphere::reports
