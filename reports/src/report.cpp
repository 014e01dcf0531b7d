#include "roughsphere/reports/report.hpp"

#include <fmt/format.h>
#include <fcntl.h>  // AT_FDCWD
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <set>
#include <cerrno>
#include <cstring>
#include <cstdio>  // renameat2, RENAME_EXCHANGE (glibc 2.28+)
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "roughsphere/datasets/atomic_file.hpp"
#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/temporaries.hpp"
#include "roughsphere/datasets/write_lock.hpp"
#include "roughsphere/datasets/store.hpp"
#include "roughsphere/datasets/sweep_table.hpp"
#include "roughsphere/reports/envelope.hpp"
#include "roughsphere/reports/figures.hpp"
#include "roughsphere/reports/physics_figures.hpp"
#include "roughsphere/reports/validation_run.hpp"
#include "roughsphere/reports/writers.hpp"

namespace roughsphere::reports {
namespace fs = std::filesystem;

namespace {

// The envelope is drawn for the material the paper's figures use (AISI 304 as often quoted:
// c1 6.27 GPa, c2 -0.23) on E' = 112 GPa, i.e. c1/E' = 0.05598.
constexpr double kEnvelopeC2 = -0.23, kEnvelopeC1OverE = 6.27e9 / 112e9;

void say(const ReportRequest& r, const std::string& text) {
  if (r.progress) r.progress(text);
}

Figure figure(const std::string& id, const std::string& caption, const Plot& plot) {
  return {id, caption, render_svg(plot)};
}

std::vector<Figure> report_figures(const ReportData& d, const std::vector<datasets::DataSet>& sets,
                                   const CorrelationCoefficients& coefficients) {
  std::vector<Figure> figures;
  for (const datasets::DataSet& s : sets)
    for (Quantity q : {Quantity::contact_radius, Quantity::compliance}) {
      const bool has = q == Quantity::contact_radius ? s.has_contact_radius() : s.has_compliance();
      const std::string id = "set-" + s.name + "-" + to_string(q);
      const std::string kind = std::string(" (") + kind_word(s.synthetic) + " data)";
      if (!has) {
        figures.push_back({id, s.name + kind + ": no " + display_name(q) + " data", ""});
        continue;
      }
      figures.push_back(figure(id, s.name + kind + ": " + display_name(q) +
                                       ", models against data (as the paper's Figs. 11 and 12)",
                               model_against_data(d.comparisons, s.name, q, s.synthetic)));
      figures.push_back(figure(id + "-measured-units", s.name + kind + ": " + display_name(q) +
                                                           " against load in the units it was measured in",
                               measured_units(d.comparisons, s.name, q, s.synthetic)));
    }
  for (Quantity q : {Quantity::contact_radius, Quantity::compliance}) {
    bool any = false;
    for (bool synthetic : {false, true}) {
      const bool present = std::any_of(d.comparisons.begin(), d.comparisons.end(), [&](const Comparison& c) {
        return c.set == pooled_name(synthetic) && c.quantity == q;
      });
      if (!present) continue;
      any = true;
      figures.push_back(figure("residuals-" + to_string(q) + "-" + pooled_name(synthetic),
                               std::string("Residuals against alpha: ") + display_name(q) + ", " + pooled_name(synthetic) +
                                   " (every " + kind_word(synthetic) + " set pooled)",
                               residuals_against_alpha(d.comparisons, q, synthetic)));
    }
    if (!any) figures.push_back({"residuals-" + to_string(q), std::string("Residuals against alpha: no ") + display_name(q) + " data in this run", ""});
  }
  const FullModelOptions full{};
  figures.push_back(figure("fig8", "P0' against alpha with Greenwood-Tripp (as the paper's Fig. 8)",
                           p0_against_alpha_fig8(full, coefficients)));
  figures.push_back(figure("fig3", "Pressure profiles of the full model for several roughnesses at rho 25 mm, E' 112 GPa, F 50 N, c1 6.27 GPa, c2 -0.23, with Hertz (as the paper's Fig. 3)", pressure_profiles_fig3(full)));
  figures.push_back(figure("fig4", "P/P0 against r/a_L: the full model at several alpha (lines) and the compact model's general profile, Eq. 12, with its own gamma (points) (as the paper's Fig. 4)",
                           normalised_profiles_fig4(full, coefficients)));
  for (const Envelope& e : d.envelope_panels)
    figures.push_back(figure(fmt::format("envelope-c2={:g}", e.c2),
                             "Validity envelope of Eqs. 17-18 (colour: largest error in P0' and a_L' "
                             "against the full model; black: the 4.5 % contour): " + e.source,
                             envelope_map(e)));
  if (!d.speed.empty()) figures.push_back(figure("speed", "Speed against error", speed_against_error(d.speed)));
  return figures;
}


}  // namespace

namespace {

std::string utc_now_iso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

bool in_folder(const std::string& file, const std::string& folder) {
  std::error_code ec;
  return fs::equivalent(fs::absolute(file).parent_path(), folder, ec) && !ec;
}

/// The gates of this run: the defaults, the shipped gates for the shipped sets in the run, then
/// the user's file.
GateTable gates_for_run(const ReportRequest& request, const ReportData& d) {
  GateTable gates = default_gates();
  std::set<std::string> shipped_sets;
  for (const SetInfo& s : d.sets)
    if (s.shipped) shipped_sets.insert(s.name);
  if (request.shipped_gates_file && !shipped_sets.empty()) {
    const GateTable shipped = read_gates_file(*request.shipped_gates_file, gates.margin);
    for (const GateRow& row : shipped.rows)
      if (row.set == "*" || row.set == "all" || is_pooled(row.set) || shipped_sets.count(row.set))
        add_or_replace(gates, row);
    for (const ValidationGateRow& row : shipped.validation)
      if (row.set == "*" || row.set == "all" || is_pooled(row.set) || shipped_sets.count(row.set))
        add_or_replace(gates.validation, row);
    gates.margin = shipped.margin;
    gates.margin_origin = shipped.margin_origin;
  }
  if (request.gates_file) gates = merge_gates_file(gates, *request.gates_file);
  return gates;
}

}  // namespace

Report build_report(const ReportRequest& request) {
  const auto started = std::chrono::steady_clock::now();
  Report out;
  ReportData& d = out.data;
  d.generator = request.generator;
  d.coefficients = request.coefficients_label;
  d.started_utc = utc_now_iso8601();

  std::vector<datasets::DataSet> sets;
  for (const std::string& file : request.data_files) {
    say(request, "reading " + file);
    try {
      datasets::DataFile f = datasets::read_data_file(file);
      for (datasets::DataSet& s : f.sets) {
        if (std::any_of(sets.begin(), sets.end(), [&](const auto& t) { return t.name == s.name; }))
          throw ReportInputError(file + ": set '" + s.name + "' appears in more than one data file");
        d.sets.push_back(describe_set(s, file));
        d.sets.back().shipped = request.shipped_data_dir && in_folder(file, *request.shipped_data_dir);
        sets.push_back(std::move(s));
      }
    } catch (const datasets::DataError& e) {
      throw ReportInputError(e.what());
    }
  }
  if (sets.empty()) throw ReportInputError("no data sets to report on (give --data FILE)");
  std::size_t synthetic = 0;
  for (const auto& s : sets) synthetic += s.synthetic ? 1 : 0;
  if (synthetic > 0)
    d.notes.push_back(fmt::format(
        "{} of {} data sets are SYNTHETIC (generated by a seeded model with measurement-like scatter, "
        "not measured); no public digitized copy of the TA, GJM or KYH measurements was available. "
        "Measured and synthetic sets are pooled apart (all-measured, all-synthetic).",
        synthetic, sets.size()));
  for (const datasets::DataSet& s : sets) {
    if (!s.has_contact_radius()) d.notes.push_back("set " + s.name + ": no contact radius data (compliance only)");
    if (!s.has_compliance()) d.notes.push_back("set " + s.name + ": no compliance data (contact radius only)");
  }

  GateTable gates;
  BaselineRms baseline;
  try {
    gates = gates_for_run(request, d);
    if (request.baseline_file) baseline = read_baseline(*request.baseline_file, &d.notes);
  } catch (const std::runtime_error& e) {
    throw ReportInputError(e.what());
  }

  ValidationOptions vo;
  vo.coefficients = request.coefficients;
  vo.uncertainties = request.uncertainties;
  vo.progress = [&](const std::string& s) { say(request, s); };
  ValidationRun run = run_validation(sets, vo);
  d.comparisons = std::move(run.comparisons);
  d.validation = std::move(run.validation);
  d.gates = evaluate_gates(gates, d.comparisons, request.baseline_file ? &baseline : nullptr,
                           request.allow_missing);
  for (GateOutcome& g : evaluate_validation_gates(gates.validation, d.validation, request.allow_missing))
    d.gates.push_back(std::move(g));
  // An --allow-missing entry that names no gate's set allows nothing: likely a typo, said so.
  for (const std::string& entry : request.allow_missing.entries) {
    const std::string set = entry.substr(0, entry.find('/'));
    if (std::none_of(d.gates.begin(), d.gates.end(), [&](const GateOutcome& g) { return g.row.set == set; }))
      d.notes.push_back("--allow-missing " + entry + ": no gate or baseline row names the set '" + set +
                        "'; it allows nothing (check the spelling)");
  }
  d.paper_claims.push_back(eq20_claim(request.coefficients));

  if (request.sweep_file) {
    say(request, "envelope from " + *request.sweep_file);
    try {
      const datasets::SweepTable sweep = datasets::read_sweep_table(*request.sweep_file);
      const std::string name = fs::path(*request.sweep_file).filename().string();
      d.envelope = envelope_from_sweep(sweep, name, request.coefficients, kEnvelopeC2, kEnvelopeC1OverE);
      for (double c2 : sweep_c2_values(sweep, kEnvelopeC1OverE))
        d.envelope_panels.push_back(envelope_from_sweep(sweep, name, request.coefficients, c2, kEnvelopeC1OverE));
      for (PaperClaim& c : sweep_claims(sweep, request.coefficients)) d.paper_claims.push_back(std::move(c));
    } catch (const datasets::DataError& e) {
      throw ReportInputError(e.what());
    } catch (const std::runtime_error& e) {
      throw ReportInputError(*request.sweep_file + ": " + e.what());
    }
  }
  for (PaperClaim& c : data_claims(d.comparisons)) d.paper_claims.push_back(std::move(c));
  if (request.speed) {
    say(request, "timing the models");
    d.speed = measure_speed_against_error(request.coefficients);
  }

  say(request, "drawing");
  out.figures = report_figures(d, sets, request.coefficients);
  d.elapsed_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

void write_report(const Report& report, const std::string& out_dir, bool force) {
  std::string spelled = out_dir;
  while (spelled.size() > 1 && spelled.back() == '/') spelled.pop_back();  // "r/" is the folder r
  datasets::TargetKind kind{};
  try {
    kind = datasets::check_output_target(spelled);  // "", ".", "..", devices, FIFOs, loops refused
  } catch (const datasets::DataError& e) {
    throw ReportInputError(e.what());
  }
  if (kind == datasets::TargetKind::regular_file) throw ReportInputError(out_dir + ": is a file, not a folder; a report is written into a folder");
  const fs::path target = fs::absolute(spelled).lexically_normal();
  const fs::path parent = target.parent_path();
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    throw ReportInputError(out_dir + ": the folder " + parent.string() + " does not exist");

  // One writer at a time: the checks below and the swap are one step (write_lock.hpp).
  const datasets::WriteLock lock(target);
  datasets::remove_stale_temporaries(parent);
  const auto occupied = [&] {
    const datasets::TargetKind now = datasets::check_output_target(target);
    if (now == datasets::TargetKind::regular_file) throw ReportInputError(out_dir + ": is a file, not a folder; a report is written into a folder");
    std::error_code empty_error;
    return now == datasets::TargetKind::directory && !fs::is_empty(target, empty_error);
  };
  if (occupied() && !force)
    throw ReportInputError(out_dir + ": exists and is not empty; pass --force to replace it");

  // Build the new report beside the target, then swap: an interrupted run leaves the old one.
  // The PID in the name lets a later run sweep what a killed one left (temporaries.hpp).
  std::string pattern =
      (parent / (target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-XXXXXX")).string();
  if (!mkdtemp(pattern.data()))
    throw ReportInputError(out_dir + ": cannot create a folder in " + parent.string() + ": " +
                           std::strerror(errno));
  const fs::path temporary = pattern;
  const datasets::TemporaryGuard registered(temporary);  // a signal now removes it
  try {
    auto write = [&](const char* name, const std::string& text) {
      try {
        datasets::write_bytes_to(temporary / name, text, (target / name).string());
      } catch (const datasets::DataError& e) {
        throw ReportInputError(e.what());
      }
    };
    write("index.html", index_html(report.data, report.figures));
    write("summary.json", summary_json(report.data).dump(2) + "\n");
    write("summary.md", summary_markdown(report.data));
    write("gates.junit.xml", junit_xml(report.data));
    write("predictions.csv", predictions_csv(report.data));
    write("validation.csv", validation_csv(report.data.validation));
    if (!report.data.envelope.points.empty()) write("envelope.csv", envelope_csv(report.data.envelope));
    fs::permissions(temporary, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                   fs::perms::others_read | fs::perms::others_exec);
    if (fs::exists(target)) {
      // Swap the two folders in one step (Linux renameat2 RENAME_EXCHANGE): at every instant the
      // target holds either the complete old report or the complete new one. The temporary name
      // then holds the old report, which is removed.
      if (::renameat2(AT_FDCWD, temporary.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
        fs::remove_all(temporary);
      } else {
        // A file system without the exchange: two renames, with a short window without a target.
        const fs::path old = temporary.string() + ".old";
        fs::rename(target, old);
        fs::rename(temporary, target);
        fs::remove_all(old);
      }
    } else if (::renameat2(AT_FDCWD, temporary.c_str(), AT_FDCWD, target.c_str(), RENAME_NOREPLACE) != 0) {
      // RENAME_NOREPLACE: never onto a folder that appeared meanwhile (plain rename(2) would
      // replace an empty one). EINVAL: a file system without it.
      if (errno != EINVAL) throw ReportInputError(out_dir + ": cannot create: " + std::strerror(errno));
      fs::rename(temporary, target);
    }
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(temporary, ignored);
    throw;
  }
}

}  // namespace roughsphere::reports
