#include "roughsphere/scenes/error_envelope.hpp"

#include <cstring>
#include <cerrno>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <stdexcept>
#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/input_file.hpp"

#include "roughsphere/model/compact.hpp"
#include "roughsphere/model/extended.hpp"
#include "roughsphere/model/invalid_input.hpp"
#include "roughsphere/model/parameter_ranges.hpp"

namespace roughsphere::scenes {

std::string_view model_name(Model m) {
  switch (m) {
    case Model::hertz: return "hertz";
    case Model::compact: return "compact";
    case Model::extended: return "extended";
    case Model::full: return "full";
  }
  return "unknown";
}

std::optional<Model> model_from_name(std::string_view name) {
  for (Model m : {Model::hertz, Model::compact, Model::extended, Model::full})
    if (model_name(m) == name) return m;
  return std::nullopt;
}

double effective_hardness_ratio(double c1_Pa, double c2, double sigma_m, double slope, double Eprime_Pa) {
  if (c2 == 0.0) return c1_Pa / Eprime_Pa;
  // d_v = sqrt(2 pi) a_s and a_s = sqrt(8/pi) (sigma/m) erfcx: the factor is 4 sigma / m (Eq. 5, 6).
  return c1_Pa * std::pow(4.0 * sigma_m / (slope * 1e-6), c2) / Eprime_Pa;
}

namespace {

void sorted_unique(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end(), [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::abs(b); }), v.end());
}

std::size_t position(const std::vector<double>& axis, double x) {
  for (std::size_t i = 0; i < axis.size(); ++i)
    if (std::abs(axis[i] - x) <= 1e-9 * std::max(1.0, std::abs(x))) return i;
  throw std::logic_error("envelope axis lookup");
}

/// The grid indices bracketing x: {i, i} on a node, {i, i+1} between; nullopt outside.
std::optional<std::pair<std::size_t, std::size_t>> bracket(const std::vector<double>& axis, double x) {
  // axis is sorted ascending (sorted_unique); a value within 1e-9 (relative) of a node is on it.
  for (std::size_t i = 0; i < axis.size(); ++i) {
    if (std::abs(axis[i] - x) <= 1e-9 * std::max(1.0, std::abs(x))) return std::make_pair(i, i);
    if (i + 1 < axis.size() && x > axis[i] && x < axis[i + 1]) return std::make_pair(i, i + 1);
  }
  return std::nullopt;
}

double round_up(double x) {
  if (!std::isfinite(x) || x == 0.0) return x;
  const double scale = std::pow(10.0, std::floor(std::log10(x)) - 2);
  return std::ceil(x / scale * (1 - 1e-12)) * scale;
}

}  // namespace

void ErrorEnvelope::index() {
  alpha_.clear();
  tau_.clear();
  c2_.clear();
  for (const auto& r : rows) {
    alpha_.push_back(r.alpha);
    tau_.push_back(r.tau);
    c2_.push_back(r.c2);
  }
  sorted_unique(alpha_);
  sorted_unique(tau_);
  sorted_unique(c2_);
  node_rows_.assign(alpha_.size() * tau_.size() * c2_.size(), {});
  for (std::size_t n = 0; n < rows.size(); ++n) {
    const auto& r = rows[n];
    node_rows_[node(position(alpha_, r.alpha), position(tau_, r.tau), position(c2_, r.c2))].push_back(n);
  }
  for (auto& list : node_rows_)
    std::sort(list.begin(), list.end(), [this](std::size_t a, std::size_t b) { return rows[a].h < rows[b].h; });
}

std::optional<double> ErrorEnvelope::bound(Model m, const EnvelopePoint& p, const OutputSet& outputs) const {
  if (m == Model::full) return std::nullopt;
  const auto bi = bracket(alpha_, p.alpha), bj = bracket(tau_, p.tau), bk = bracket(c2_, p.c2);
  if (!bi || !bj || !bk) return std::nullopt;
  double worst = 0.0;
  bool any_output = false;
  for (std::size_t i : {bi->first, bi->second})
    for (std::size_t j : {bj->first, bj->second})
      for (std::size_t k : {bk->first, bk->second}) {
        const auto& list = node_rows_[node(i, j, k)];
        // The two rows whose h brackets p.h (h grows with c1 along the list).
        std::size_t lo = list.size(), hi = list.size();
        for (std::size_t n = 0; n < list.size(); ++n) {
          const double h = rows[list[n]].h;
          if (std::abs(h - p.h) <= 1e-12 * h) { lo = hi = n; break; }
          if (n + 1 < list.size() && p.h > h && p.h < rows[list[n + 1]].h) { lo = n; hi = n + 1; break; }
        }
        if (lo == list.size()) return std::nullopt;
        for (std::size_t n : {lo, hi}) {
          const EnvelopeRow& row = rows[list[n]];
          const auto& err = m == Model::hertz     ? row.hertz_error
                            : m == Model::compact ? row.compact_error
                                                  : row.extended_error;
          for (int o = 0; o < scalar_output_count; ++o) {
            if (!outputs.has(static_cast<Output>(o))) continue;
            any_output = true;
            if (!std::isfinite(err[o])) return std::nullopt;
            worst = std::max(worst, err[o]);
          }
        }
      }
  if (!any_output) return std::nullopt;
  return worst + reference_tolerance;
}

ErrorEnvelope envelope_from_sweep(const datasets::SweepTable& sweep, const std::string& source) {
  ErrorEnvelope e;
  e.source = source;
  e.grid = sweep.grid;
  // The sweep command records its full-model tolerance at the end of the grid description.
  std::smatch m;
  static const std::regex tol_re("tolerance ([0-9.eE+-]+)");
  if (!std::regex_search(sweep.grid, m, tol_re))
    throw std::runtime_error(source + ": the sweep's grid description does not state its tolerance");
  e.reference_tolerance = std::stod(m[1].str());
  const auto& col = [&](const char* n) -> const std::vector<double>& { return sweep.column(n).values; };
  const auto &alpha = col("alpha"), &tau = col("tau"), &c2 = col("c2"), &c1 = col("c1_over_Eprime");
  const auto &rho = col("rho"), &Ep = col("Eprime"), &sigma = col("sigma"), &slope = col("slope"), &load = col("load");
  const auto &P0 = col("P0_ratio"), &aL = col("a_L_ratio"), &gamma = col("gamma"), &kappa = col("kappa_ratio");
  const double nan = std::nan("");
  for (std::size_t i = 0; i < sweep.rows(); ++i) {
    EnvelopeRow r;
    r.alpha = alpha[i];
    r.tau = tau[i];
    r.c2 = c2[i];
    r.c1_over_Eprime = c1[i];
    r.h = effective_hardness_ratio(c1[i] * Ep[i], c2[i], sigma[i], slope[i], Ep[i]);
    r.hertz_error.fill(nan);
    r.compact_error.fill(nan);
    r.extended_error.fill(nan);
    if (sweep.status[i] == "converged") {
      const int a = static_cast<int>(Output::a_L), p = static_cast<int>(Output::P0),
                g = static_cast<int>(Output::gamma), k = static_cast<int>(Output::kappa);
      // Hertz: P0' = a_L' = kappa' = 1 and gamma = 1/2 by definition.
      r.hertz_error[a] = std::abs(1.0 / aL[i] - 1.0);
      r.hertz_error[p] = std::abs(1.0 / P0[i] - 1.0);
      r.hertz_error[g] = std::abs(0.5 / gamma[i] - 1.0);
      r.hertz_error[k] = std::abs(1.0 / kappa[i] - 1.0);
      ContactParameters c{rho[i], Ep[i], sigma[i], slope[i], load[i]};
      try {
        const CompactResult cr = compact_model(c);
        if (cr.report.usable()) {
          r.compact_error[a] = std::abs(cr.a_L_ratio / aL[i] - 1.0);
          r.compact_error[p] = std::abs(cr.P0_ratio / P0[i] - 1.0);
          r.compact_error[g] = std::abs(cr.gamma / gamma[i] - 1.0);
          r.compact_error[k] = std::abs(cr.kappa_ratio / kappa[i] - 1.0);
        }
      } catch (const InvalidInput&) {
        // left NaN: no measurement
      }
      try {
        // The sweep's plastic law is c1 = (c1/E') E' with exponent c2 (the frame of its rows).
        const ExtendedResult xr = extended_model(c, MicrohardnessParameters{c1[i] * Ep[i], c2[i]});
        if (xr.report.usable()) {
          r.extended_error[a] = std::abs(xr.a_L_ratio / aL[i] - 1.0);
          r.extended_error[p] = std::abs(xr.P0_ratio / P0[i] - 1.0);
          r.extended_error[g] = std::abs(xr.gamma / gamma[i] - 1.0);
          r.extended_error[k] = std::abs(xr.kappa_ratio / kappa[i] - 1.0);
        }
      } catch (const InvalidInput&) {
        // left NaN: outside the extended model's inputs
      }
    }
    e.rows.push_back(r);
  }
  e.index();
  return e;
}

std::string envelope_to_json(const ErrorEnvelope& e) {
  // One row per line keeps the file diffable; errors are rounded up, never down.
  std::ostringstream out;
  auto num = [](double x) { return std::isfinite(x) ? fmt::format("{:.4g}", x) : std::string("null"); };
  out << "{\n  \"schema\": \"roughsphere-scene-envelope\",\n  \"schema_version\": 2,\n";
  out << "  \"source\": " << nlohmann::json(e.source).dump() << ",\n";
  out << "  \"grid\": " << nlohmann::json(e.grid).dump() << ",\n";
  out << "  \"reference_tolerance\": " << num(e.reference_tolerance) << ",\n";
  out << "  \"method\": " << nlohmann::json(
      "relative error |model/full - 1| of Hertz, of the compact model (paper coefficients, Eq. 18) "
      "and of the extended model (docs/extended-model.md) against the full model, per sweep case, "
      "rounded up to 3 significant digits; null where the full model did not converge or the closed "
      "form is outside its range (compact: P0' >= 0.01; extended: its fitted envelope). h = c1 (4 sigma/(m "
      "1um))^c2 / E'. Regenerate with: roughsphere scene envelope --out scenes/envelope.json").dump() << ",\n";
  out << "  \"columns\": [\"alpha\", \"tau\", \"c2\", \"c1_over_Eprime\", \"h\", "
         "\"hertz_a_L\", \"hertz_P0\", \"hertz_gamma\", \"hertz_kappa\", "
         "\"compact_a_L\", \"compact_P0\", \"compact_gamma\", \"compact_kappa\", "
         "\"extended_a_L\", \"extended_P0\", \"extended_gamma\", \"extended_kappa\"],\n";
  out << "  \"rows\": [\n";
  for (std::size_t i = 0; i < e.rows.size(); ++i) {
    const auto& r = e.rows[i];
    out << "    [" << fmt::format("{:.10g}, {:.10g}, {:.10g}, {:.10g}, {:.10g}", r.alpha, r.tau, r.c2, r.c1_over_Eprime, r.h);
    for (double x : r.hertz_error) out << ", " << num(round_up(x));
    for (double x : r.compact_error) out << ", " << num(round_up(x));
    for (double x : r.extended_error) out << ", " << num(round_up(x));
    out << (i + 1 < e.rows.size() ? "],\n" : "]\n");
  }
  out << "  ]\n}\n";
  return out.str();
}

ErrorEnvelope read_envelope(const std::string& path) {
  std::string text;
  try {
    text = datasets::read_input_file(path);
  } catch (const datasets::DataError& ex) {
    throw std::runtime_error(std::string("the envelope file ") + ex.what());
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& ex) {
    throw std::runtime_error(path + ": not valid JSON: " + ex.what());
  }
  const int version = j.value("schema", "") == "roughsphere-scene-envelope" ? j.value("schema_version", 0) : 0;
  if (version != 1 && version != 2)
    throw std::runtime_error(path + ": not a roughsphere-scene-envelope version 1 or 2 file");
  // Version 1 has no extended-model columns: read as no measurement (the model is not chosen).
  const std::size_t columns = version == 1 ? 13 : 17;
  // Every entry is checked before use: a corrupted file (errors of -1, a negative reference
  // tolerance, NaN) would otherwise give negative or zero bounds, and a model chosen on them.
  auto refuse = [&path](const std::string& entry, const std::string& what) -> void {
    throw std::runtime_error(path + ": " + entry + ": " + what + " (regenerate the file with "
                             "'roughsphere scene envelope --out FILE --force')");
  };
  auto number = [&](const nlohmann::json& x, const std::string& entry) {
    if (!x.is_number()) refuse(entry, x.dump() + " is not a number");
    return x.get<double>();
  };
  auto in_range = [&](const ranges::Range& range, double v, const std::string& entry) {
    if (auto message = ranges::check(range, v, entry)) refuse(entry, *message);
    return v;
  };
  // A relative error: null where the sweep had none, else finite and >= 0 (a bound of zero or
  // below would let a model serve every case with the reference tolerance alone).
  auto error = [&](const nlohmann::json& x, const std::string& entry) {
    if (x.is_null()) return std::nan("");
    const double v = number(x, entry);
    if (!(std::isfinite(v) && v >= 0.0)) refuse(entry, fmt::format("error {} must be finite and >= 0, or null", v));
    return v;
  };
  ErrorEnvelope e;
  if (!j.contains("source") || !j["source"].is_string()) refuse("source", "missing or not a string");
  if (!j.contains("grid") || !j["grid"].is_string()) refuse("grid", "missing or not a string");
  e.source = j["source"].get<std::string>();
  e.grid = j["grid"].get<std::string>();
  if (!j.contains("reference_tolerance")) refuse("reference_tolerance", "missing");
  e.reference_tolerance =
      in_range(ranges::tolerance, number(j["reference_tolerance"], "reference_tolerance"), "reference_tolerance");
  if (!j.contains("rows") || !j["rows"].is_array()) refuse("rows", "missing or not an array");
  std::size_t index = 0;
  for (const auto& row : j["rows"]) {
    const std::string at = "rows[" + std::to_string(index++) + "]";
    if (!row.is_array() || row.size() != columns)
      refuse(at, fmt::format("a row of a version {} file must be an array of {} columns", version, columns));
    EnvelopeRow r;
    r.alpha = in_range(ranges::alpha, number(row[0], at + "[0]"), at + " alpha");
    r.tau = in_range(ranges::tau, number(row[1], at + "[1]"), at + " tau");
    r.c2 = in_range(ranges::c2, number(row[2], at + "[2]"), at + " c2");
    r.c1_over_Eprime = in_range(ranges::c1_over_Eprime, number(row[3], at + "[3]"), at + " c1_over_Eprime");
    r.h = number(row[4], at + "[4]");
    if (!(std::isfinite(r.h) && r.h > 0.0)) refuse(at + " h", fmt::format("h = {} must be finite and > 0", r.h));
    for (int o = 0; o < scalar_output_count; ++o) {
      r.hertz_error[o] = error(row[5 + o], at + "[" + std::to_string(5 + o) + "] (Hertz error)");
      r.compact_error[o] = error(row[9 + o], at + "[" + std::to_string(9 + o) + "] (compact error)");
      r.extended_error[o] = version == 1 ? std::nan("")
                                         : error(row[13 + o], at + "[" + std::to_string(13 + o) + "] (extended error)");
    }
    e.rows.push_back(r);
  }
  if (e.rows.empty()) throw std::runtime_error(path + ": no rows");
  e.index();
  return e;
}

}  // namespace roughsphere::scenes
