// Issue 12's user journey as ONE scenario, through the executable as a user runs it: a
// WebPlotDigitizer CSV (one dataset, and the wide export of two), and a plain table ->
// `datasets import` -> `datasets show` / `validate` -> `fit` (weighted where the selected points
// carry uncertainties, per quantity) -> `report` with the user's sets alone and beside the shipped
// ones -> save the baseline -> perturb the data -> `report --baseline` fails with exit 1 and a line
// naming set, quantity, baseline value, new value and margin. Every set with one quantity, either
// one, goes through every command.
//
// The numbers are never invented: every point comes from a shipped synthetic set (the seeded
// generator, `datasets generate`), written as a digitizer or a table would hold it. The sets are
// TEST FIXTURES labelled measured, to exercise the measured path; their titles and sources say so.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>

#include "own_data_fixtures.hpp"
#include "run_cli.hpp"
#include "test_files.hpp"

using namespace roughsphere::test;
namespace fs = std::filesystem;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

/// The data rows of an exported CSV, by column header ("load [N]" -> values).
std::map<std::string, std::vector<std::string>> columns_of(const fs::path& csv) {
  std::ifstream in(csv);
  std::vector<std::string> headers;
  std::map<std::string, std::vector<std::string>> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto cells = csv_cells(line);
    if (headers.empty()) {
      headers = cells;
      continue;
    }
    for (std::size_t i = 0; i < cells.size(); ++i) out[headers[i]].push_back(cells[i]);
  }
  return out;
}

/// The top-level `key = value` lines of an exported metadata TOML (one line each), in file order:
/// the set's attributes, not its [import] provenance or [uncertainty] tables (which a digitizing
/// user writes afresh, and whose keys repeat the attributes' names).
std::vector<std::pair<std::string, std::string>> toml_lines(const fs::path& toml) {
  std::ifstream in(toml);
  std::vector<std::pair<std::string, std::string>> out;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] == '[') break;  // the first table ends the top level
    const auto eq = line.find(" = ");
    if (line.empty() || line[0] == '#' || eq == std::string::npos) continue;
    out.emplace_back(line.substr(0, eq), line.substr(eq + 3));
  }
  return out;
}

/// A value in SI scaled to a unit, with 6 significant digits, as a digitizer reads it off a figure.
std::string in_unit(const std::string& si, double per_unit) { return fmt::format("{:.6g}", std::stod(si) * per_unit); }

/// The RMS of one comparison row of a summary.json.
double rms_of(const nlohmann::json& summary, const std::string& set, const std::string& model, const std::string& quantity) {
  for (const auto& c : summary["comparisons"])
    if (c["set"] == set && c["model"] == model && c["quantity"] == quantity) return c["rms_rel"].get<double>();
  FAIL("no comparison " << set << "/" << model << "/" << quantity);
  return NAN;
}

}  // namespace

TEST_CASE("the own-data journey: WebPlotDigitizer and table -> import -> fit -> report -> baseline gate",
          "[cli][journey]") {
  const fs::path dir = fresh_dir("journey");
  const fs::path shipped = shipped_data();

  // --- 1. The user's files, as a digitizer and a spreadsheet write them ----------------------
  // (a) One WebPlotDigitizer dataset: contact radius in mm against load in N (radius only).
  export_fixture(dir, "synthetic-full.h5", "ss-r100mm-s0.5um", "src-wpd", Keep::radius_only, true);
  {
    const auto cols = columns_of(dir / "src-wpd.csv");
    std::ofstream wpd(dir / "fig3-radius.csv");
    wpd << "X,Y\n";
    for (std::size_t i = 0; i < cols.at("load [N]").size(); ++i)
      wpd << cols.at("load [N]")[i] << "," << in_unit(cols.at("contact_radius [m]")[i], 1e3) << "\n";
    std::ofstream meta(dir / "fig3-radius.toml");
    for (const auto& [key, value] : toml_lines(dir / "src-wpd.toml"))
      meta << key << " = " << (key == "name" ? "\"fig3-radius\"" : value) << "\n";
    meta << "\n[webplotdigitizer]\nx = \"load [N]\"\ny = \"contact_radius [mm]\"\n";
  }
  // (b) WebPlotDigitizer's wide export of two datasets: compliance in um (compliance only), two
  // specimens that differ in rho, sigma and their microhardness (given per dataset).
  export_fixture(dir, "synthetic-full.h5", "ss-r12.7mm-s1.2um", "src-a", Keep::compliance_only, true);
  export_fixture(dir, "synthetic-full.h5", "ss-r25mm-s3um", "src-b", Keep::compliance_only, true);
  {
    const auto a = columns_of(dir / "src-a.csv"), b = columns_of(dir / "src-b.csv");
    std::ofstream wide(dir / "fig7-compliance.csv");
    wide << "ball A,,ball B,\nX,Y,X,Y\n";
    const std::size_t rows = std::max(a.at("load [N]").size(), b.at("load [N]").size());
    for (std::size_t i = 0; i < rows; ++i) {
      auto pair = [&](const std::map<std::string, std::vector<std::string>>& c) -> std::string {
        if (i >= c.at("load [N]").size()) return ",";
        return c.at("load [N]")[i] + "," + in_unit(c.at("compliance [m]")[i], 1e6);
      };
      wide << pair(a) << "," << pair(b) << "\n";
    }
    // Attributes the two share at the top; the rest per dataset.
    const auto ta = toml_lines(dir / "src-a.toml"), tb = toml_lines(dir / "src-b.toml");
    std::map<std::string, std::string> mb(tb.begin(), tb.end());
    std::ofstream meta(dir / "fig7-compliance.toml");
    std::string per_a, per_b;
    for (const auto& [key, value] : ta) {
      if (key == "name") {
        meta << "name = \"fig7\"\n";
      } else {
        // At the top (required attributes such as title and source must be there), and where
        // ball B differs, in both datasets' own tables.
        meta << key << " = " << value << "\n";
        if (mb.count(key) && mb.at(key) != value) {
          per_a += key + " = " + value + "\n";
          per_b += key + " = " + mb.at(key) + "\n";
        }
      }
    }
    meta << "\n[webplotdigitizer]\nx = \"load [N]\"\ny = \"compliance [um]\"\n";
    meta << "\n[webplotdigitizer.sets.\"ball A\"]\n" << per_a << "\n[webplotdigitizer.sets.\"ball B\"]\n" << per_b;
  }
  // (c) A plain table with both quantities and their standard uncertainties (SI, as exported).
  export_fixture(dir, "synthetic-full.h5", "ss-r12.7mm-s1.2um", "table-both", Keep::both, true);

  // --- 2. datasets import: one file with all four sets ----------------------------------------
  const fs::path mine = dir / "mine.h5";
  const auto imported = run_cli("datasets import --csv " + q(dir / "fig3-radius.csv") + " --meta " +
                                q(dir / "fig3-radius.toml") + " --csv " + q(dir / "fig7-compliance.csv") + " --meta " +
                                q(dir / "fig7-compliance.toml") + " --csv " + q(dir / "table-both.csv") + " --meta " +
                                q(dir / "table-both.toml") + " --out " + q(mine));
  INFO(imported.out << imported.err);
  REQUIRE(imported.exit_code == 0);
  const std::vector<std::string> sets{"fig3-radius", "fig7-ball_A", "fig7-ball_B", "table-both"};
  // What each set measured, and the fit weights its points allow (only the table has uncertainties).
  const std::map<std::string, nlohmann::json> weights{
      {"fig3-radius", {{"a_L_ratio", "none"}}},
      {"fig7-ball_A", {{"kappa_ratio", "none"}}},
      {"fig7-ball_B", {{"kappa_ratio", "none"}}},
      {"table-both", {{"a_L_ratio", "per_point"}, {"kappa_ratio", "per_point"}}}};
  REQUIRE(run_cli("datasets validate " + q(mine)).exit_code == 0);

  // --- 3. every set through show and fit ------------------------------------------------------
  for (const std::string& set : sets) {
    INFO("set " << set);
    const auto show = run_cli("datasets show " + q(mine) + " --set " + set + " --json");
    INFO(show.err);
    REQUIRE(show.exit_code == 0);
    CHECK(nlohmann::json::parse(show.out).value("synthetic", true) == false);  // the measured fixture label survives
    const auto fit = run_cli("fit --correlation eq18 --data " + q(mine) + " --set " + set + " --json --out " +
                             q(dir / ("coefficients-" + set + ".json")));
    INFO(fit.err);
    REQUIRE(fit.exit_code == 0);
    CHECK(nlohmann::json::parse(fit.out).at("weights") == weights.at(set));
  }

  // Weights chosen per quantity within one set: the table without its compliance uncertainty
  // column weights a_L' by its radius uncertainties and leaves kappa' unweighted (issue 12's
  // example). The same CSV is also fitted directly (`fit --data CSV --meta TOML`, import's format).
  {
    std::ifstream in(dir / "table-both.csv");
    std::ofstream out(dir / "table-mixed.csv");
    std::vector<bool> keep;
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] == '#') continue;
      const auto cells = csv_cells(line);
      if (keep.empty())
        for (const auto& h : cells) keep.push_back(h.rfind("compliance_uncertainty", 0) != 0);
      std::string row;
      for (std::size_t i = 0; i < cells.size(); ++i)
        if (keep[i]) row += (row.empty() ? "" : ",") + cells[i];
      out << row << "\n";
    }
  }
  const nlohmann::json mixed_weights{{"a_L_ratio", "per_point"}, {"kappa_ratio", "none"}};
  REQUIRE(run_cli("datasets import --csv " + q(dir / "table-mixed.csv") + " --meta " + q(dir / "table-both.toml") +
                  " --out " + q(dir / "mixed.h5")).exit_code == 0);
  for (const std::string& source : {"--data " + q(dir / "mixed.h5") + " --set table-both",
                                    "--data " + q(dir / "table-mixed.csv") + " --meta " + q(dir / "table-both.toml")}) {
    INFO(source);
    const auto fit = run_cli("fit --correlation eq18 " + source + " --json --force --out " + q(dir / "coefficients-mixed.json"));
    INFO(fit.err);
    REQUIRE(fit.exit_code == 0);
    CHECK(nlohmann::json::parse(fit.out).at("weights") == mixed_weights);
  }

  // --- 4. report: the user's sets alone, then beside the shipped ones ---------------------------
  const auto alone = run_cli("report --no-speed --data " + q(mine) + " --out " + q(dir / "alone"));
  INFO(alone.out << alone.err);
  REQUIRE(alone.exit_code == 0);
  const std::string alone_html = read_bytes(dir / "alone" / "index.html");
  CHECK_THAT(alone_html, Catch::Contains("fig3-radius (measured data): no compliance data"));
  CHECK_THAT(alone_html, Catch::Contains("fig7-ball_A (measured data): no contact radius data"));
  // The summary is held in a variable: a range-for over read_json(...)["gates"] would iterate a
  // temporary that is destroyed before the loop body (ASan: heap-use-after-free).
  const auto alone_summary = read_json(dir / "alone" / "summary.json");
  for (const auto& g : alone_summary["gates"])
    CHECK((g["set"] != "all-synthetic" || g["skipped"] == true));  // no synthetic set alone

  std::string beside_args = "report --no-speed --data " + q(mine);
  for (const char* f : {"synthetic-full.h5", "synthetic-greenwood-tripp.h5"}) beside_args += " --data " + q(shipped / f);
  const auto beside = run_cli(beside_args + " --out " + q(dir / "beside"));
  INFO(beside.out << beside.err);
  REQUIRE(beside.exit_code == 0);  // the shipped gates still apply to the shipped sets
  const auto baseline = read_json(dir / "beside" / "summary.json");
  bool measured_pool = false, synthetic_pool = false;
  for (const auto& c : baseline["comparisons"]) {
    measured_pool = measured_pool || (c["set"] == "all-measured" && c["synthetic"] == false);
    synthetic_pool = synthetic_pool || (c["set"] == "all-synthetic" && c["synthetic"] == true);
    CHECK(c["set"] != "all");
  }
  CHECK(measured_pool);
  CHECK(synthetic_pool);
  // predictions.csv: every point of the user's sets, labelled measured.
  const std::string predictions = read_bytes(dir / "beside" / "predictions.csv");
  for (const std::string& set : sets) CHECK_THAT(predictions, Catch::Contains("\n" + set + ",measured,compact,"));

  // --- 5. save the baseline, perturb the data, and the baseline gate catches it -----------------
  const fs::path saved = dir / "baseline-summary.json";
  fs::copy_file(dir / "beside" / "summary.json", saved);
  {
    // The table's contact radii read 4 % too large (a calibration slip): the compact model's
    // radius RMS on that set grows from 2.9 % to about 5 %, still inside the 6.2 % bound, so
    // only the baseline gate can catch it.
    std::ifstream in(dir / "table-both.csv");
    std::ofstream out(dir / "table-perturbed.csv");
    std::vector<std::string> headers;
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] == '#') continue;
      auto cells = csv_cells(line);
      if (headers.empty()) {
        headers = cells;
      } else {
        for (std::size_t i = 0; i < cells.size(); ++i)
          if (headers[i].rfind("contact_radius", 0) == 0) cells[i] = fmt::format("{:.17g}", 1.04 * std::stod(cells[i]));
      }
      std::string row;
      for (const auto& c : cells) row += (row.empty() ? "" : ",") + c;
      out << row << "\n";
    }
  }
  const fs::path perturbed = dir / "perturbed.h5";
  REQUIRE(run_cli("datasets import --csv " + q(dir / "fig3-radius.csv") + " --meta " + q(dir / "fig3-radius.toml") +
                  " --csv " + q(dir / "fig7-compliance.csv") + " --meta " + q(dir / "fig7-compliance.toml") +
                  " --csv " + q(dir / "table-perturbed.csv") + " --meta " + q(dir / "table-both.toml") + " --out " +
                  q(perturbed))
              .exit_code == 0);
  std::string after_args = "report --no-speed --data " + q(perturbed);
  for (const char* f : {"synthetic-full.h5", "synthetic-greenwood-tripp.h5"}) after_args += " --data " + q(shipped / f);
  const auto after = run_cli(after_args + " --baseline " + q(saved) + " --out " + q(dir / "after"));
  INFO(after.out << after.err);
  CHECK(after.exit_code == 1);
  const auto now = read_json(dir / "after" / "summary.json");
  const double before_rms = rms_of(baseline, "table-both", "compact", "contact_radius");
  const double after_rms = rms_of(now, "table-both", "compact", "contact_radius");
  CHECK(after_rms > before_rms * 1.05 + 0.002);  // the default margin: 5 % of the baseline + 0.2 pp
  CHECK(after_rms < 0.062);  // inside the paper's bound: no bound gate of this set fails
  CHECK_THAT(after.out, !Catch::Contains("FAIL bound gate: compact contact_radius set table-both"));
  // The failure line names set, kind, quantity, baseline value, new value, limit and margin.
  const std::string expected = fmt::format(
      "FAIL baseline gate: compact contact_radius set table-both (measured): baseline RMS {:.2f} %, new RMS {:.2f} %, "
      "limit {:.2f} % (margin 5 % of the baseline + 0.2 percentage points)",
      100 * before_rms, 100 * after_rms, 100 * (before_rms * 1.05 + 0.002));
  CHECK_THAT(after.out, Catch::Contains(expected));
  // The JUnit file carries the same failure, with the run's time and timestamp.
  const std::string junit = read_bytes(dir / "after" / "gates.junit.xml");
  CHECK_THAT(junit, Catch::Contains("baseline compact contact_radius table-both (measured)") && Catch::Contains("<failure"));
  CHECK(std::regex_search(junit, std::regex(R"(timestamp="\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ")")));
  // The untouched one-quantity sets do not regress.
  for (const char* line : {"set fig3-radius", "set fig7-ball_A", "set fig7-ball_B"})
    CHECK_THAT(after.out, !Catch::Contains(std::string("FAIL baseline gate: compact contact_radius ") + line) &&
                              !Catch::Contains(std::string("FAIL baseline gate: compact compliance ") + line));
  fs::remove_all(dir);
}
