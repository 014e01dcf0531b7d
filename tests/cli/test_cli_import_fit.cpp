// Issue 12, the data-and-fit half, end to end through the executable: a user's own sets (one
// quantity or two, with or without uncertainties) go through import, show, export, validate and
// fit; the fit weights each quantity by its own uncertainty after --set; --data takes the import
// CSV; `datasets show/export [FILE...] --set NAME`; implausible values are warned about.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <sstream>

#include "datasets_cli_runner.hpp"
#include "../test_paths.hpp"

using namespace roughsphere::test;
using Catch::Matchers::Contains;

namespace {

const std::string data_dir = std::string(roughsphere::test::source_dir()) + "/datasets/data";
const std::string shipped = shell_quote(data_dir + "/synthetic-full.h5");
std::string q(const std::filesystem::path& p) { return shell_quote(p.string()); }

// Keeps the CSV cells whose header names are in `keep` (the export writes every column).
std::string keep_columns(const std::string& csv, const std::vector<std::string>& keep) {
  std::istringstream in(csv);
  std::string line, out;
  std::vector<bool> kept;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::istringstream l(line);
    std::string c;
    while (std::getline(l, c, ',')) cells.push_back(c);
    if (kept.empty())
      for (const auto& h : cells)
        kept.push_back(std::find(keep.begin(), keep.end(), h.substr(0, h.find(" ["))) != keep.end());
    std::string row;
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (kept[i]) row += (row.empty() ? "" : ",") + cells[i];
    out += row + "\n";
  }
  return out;
}

// A shipped set with both quantities and both uncertainties (8 loads; datasets/data/README.md),
// exported to CSV + TOML in `dir`, renamed to `name`.
void export_shipped(const TempDir& dir, const std::string& name) {
  const CliResult e = run_roughsphere("datasets export " + shipped + " --set ss-r12.7mm-s1.2um --csv " +
                                      q(dir / "full.csv") + " --meta " + q(dir / "full.toml") + " --force");
  REQUIRE(e.exit_code == 0);
  std::string meta = read_bytes(dir / "full.toml");
  const auto at = meta.find("name = \"ss-r12.7mm-s1.2um\"");
  REQUIRE(at != std::string::npos);
  meta.replace(at, std::string("name = \"ss-r12.7mm-s1.2um\"").size(), "name = \"" + name + "\"");
  write_text(dir / (name + ".toml"), meta);
}

nlohmann::json fit_json(const std::string& args, CliResult* result = nullptr) {
  const CliResult r = run_roughsphere("fit " + args + " --json");
  if (result) *result = r;
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return nlohmann::json::parse(r.out);
}

}  // namespace

TEST_CASE("fit weights each quantity by its own uncertainty, decided after --set", "[cli][fit][weights]") {
  TempDir dir;
  export_shipped(dir, "radius-u");
  export_shipped(dir, "bare");
  const std::string full = read_bytes(dir / "full.csv");
  // radius-u: radius uncertainties only; bare: no uncertainty at all.
  write_text(dir / "radius-u.csv", keep_columns(full, {"load", "contact_radius", "contact_radius_uncertainty", "compliance"}));
  write_text(dir / "bare.csv", keep_columns(full, {"load", "contact_radius", "compliance"}));
  const CliResult imp = run_roughsphere("datasets import --csv " + q(dir / "radius-u.csv") + " --meta " +
                                        q(dir / "radius-u.toml") + " --csv " + q(dir / "bare.csv") + " --meta " +
                                        q(dir / "bare.toml") + " --out " + q(dir / "mine.h5"));
  INFO(imp.err);
  REQUIRE(imp.exit_code == 0);

  // Selected set: every a_L' has its radius uncertainty; no kappa' has one, and the radius
  // uncertainty must not stand in for it.
  CliResult r;
  const auto j = fit_json("--correlation eq18 --data " + q(dir / "mine.h5") + " --set radius-u --out " +
                              q(dir / "c1.json"),
                          &r);
  CHECK(j.at("weights") == nlohmann::json({{"a_L_ratio", "per_point"}, {"kappa_ratio", "none"}}));
  CHECK(j.at("fits").at(0).at("weights") == j.at("weights"));
  CHECK(r.err.find("note") == std::string::npos);

  // The whole file: half the points lack radius uncertainties, so a_L' is unweighted, and a
  // note says why.
  const auto all = fit_json("--correlation eq18 --data " + q(dir / "mine.h5") + " --out " + q(dir / "c2.json"), &r);
  CHECK(all.at("weights") == nlohmann::json({{"a_L_ratio", "none"}, {"kappa_ratio", "none"}}));
  CHECK_THAT(r.err, Contains("a_L_ratio: 8 of the 16 selected points give a contact_radius_uncertainty"));

  // The shipped set itself: both quantities weighted; the text output says so.
  const CliResult text = run_roughsphere("fit --correlation eq18 --data " + shipped +
                                         " --set ss-r12.7mm-s1.2um --out " + q(dir / "c3.json"));
  REQUIRE(text.exit_code == 0);
  CHECK_THAT(text.out, Contains("weights: a_L_ratio per-point uncertainty, kappa_ratio per-point uncertainty"));
}

TEST_CASE("fit --data takes the import CSV with its metadata", "[cli][fit][import-csv]") {
  TempDir dir;
  export_shipped(dir, "mine");
  const auto j = fit_json("--correlation eq18 --data " + q(dir / "full.csv") + " --meta " + q(dir / "mine.toml") +
                          " --out " + q(dir / "c.json"));
  CHECK(j.at("fits").at(0).at("points") == 8);
  CHECK(j.at("weights") == nlohmann::json({{"a_L_ratio", "per_point"}, {"kappa_ratio", "per_point"}}));
  // The same numbers through an HDF5 file fit to the same coefficients.
  REQUIRE(run_roughsphere("datasets import --csv " + q(dir / "full.csv") + " --meta " + q(dir / "mine.toml") +
                          " --out " + q(dir / "mine.h5")).exit_code == 0);
  const auto h = fit_json("--correlation eq18 --data " + q(dir / "mine.h5") + " --out " + q(dir / "h.json"));
  CHECK(h.at("coefficients") == j.at("coefficients"));
  // Without --meta, the import CSV is recognised and the way out named.
  const CliResult no_meta = run_roughsphere("fit --correlation eq18 --data " + q(dir / "full.csv") + " --out " +
                                            q(dir / "n.json"));
  CHECK(no_meta.exit_code == 2);
  CHECK_THAT(no_meta.err, Contains("--meta") && Contains("datasets import"));
}

TEST_CASE("a set with one quantity goes through import, show, export, validate and fit", "[cli][one-quantity]") {
  TempDir dir;
  export_shipped(dir, "compliance-only");
  export_shipped(dir, "radius-only");
  const std::string full = read_bytes(dir / "full.csv");
  write_text(dir / "compliance-only.csv", keep_columns(full, {"load", "compliance", "compliance_uncertainty"}));
  write_text(dir / "radius-only.csv", keep_columns(full, {"load", "contact_radius", "contact_radius_uncertainty"}));
  for (const std::string name : {"compliance-only", "radius-only"}) {
    INFO(name);
    const auto h5 = dir / (name + ".h5");
    const CliResult imp = run_roughsphere("datasets import --csv " + q(dir / (name + ".csv")) + " --meta " +
                                          q(dir / (name + ".toml")) + " --out " + q(h5));
    INFO(imp.err);
    REQUIRE(imp.exit_code == 0);
    const CliResult show = run_roughsphere("datasets show " + q(h5) + " --set " + name + " --json");
    REQUIRE(show.exit_code == 0);
    const auto s = nlohmann::json::parse(show.out);
    const bool radius = name == "radius-only";
    CHECK(s.at("quantities") == nlohmann::json({radius ? "contact_radius" : "compliance"}));
    CHECK(s.at("import").at("source_file") == name + ".csv");
    const CliResult exp = run_roughsphere("datasets export " + q(h5) + " --set " + name + " --csv -");
    REQUIRE(exp.exit_code == 0);
    CHECK_THAT(exp.out, Contains(radius ? "contact_radius [m]" : "compliance [m]"));
    CHECK(exp.out.find(radius ? "compliance" : "contact_radius") == std::string::npos);
    CHECK(run_roughsphere("datasets validate " + q(h5)).exit_code == 0);
    const auto j = fit_json("--correlation eq18 --data " + q(h5) + " --out " + q(dir / (name + ".json")));
    CHECK(j.at("weights") == nlohmann::json({{radius ? "a_L_ratio" : "kappa_ratio", "per_point"}}));
  }
}

TEST_CASE("datasets show and export take [FILE...] --set NAME; the old form is refused", "[cli][datasets]") {
  const std::string env = "ROUGHSPHERE_DATA_DIR=" + shell_quote(data_dir);
  // No FILE: the data folder.
  const CliResult exp = run_roughsphere("datasets export --set gt-mu4-ss-r12.7mm-s2um --csv -", env);
  INFO(exp.err);
  CHECK(exp.exit_code == 0);
  CHECK_THAT(exp.out, Contains("load [N]"));
  const CliResult show = run_roughsphere("datasets show --set gt-mu4-ss-r12.7mm-s2um --json", env);
  CHECK(show.exit_code == 0);
  // Several files: the one holding the set.
  const CliResult two = run_roughsphere("datasets show " + shipped + " " + shell_quote(data_dir + "/synthetic-greenwood-tripp.h5") +
                                        " --set gt-mu4-ss-r12.7mm-s2um");
  CHECK(two.exit_code == 0);
  CHECK_THAT(two.out, Contains("synthetic-greenwood-tripp.h5"));
  const CliResult old_form = run_roughsphere("datasets show gt-mu4-ss-r12.7mm-s2um " + shipped);
  CHECK(old_form.exit_code == 2);
  CHECK_THAT(old_form.err, Contains("datasets show [FILE...] --set gt-mu4-ss-r12.7mm-s2um"));
  const CliResult none = run_roughsphere("datasets show", env);
  CHECK(none.exit_code == 2);
  CHECK_THAT(none.err, Contains("name one with --set NAME"));
}

TEST_CASE("a WebPlotDigitizer wide export imports as one set per dataset", "[cli][webplotdigitizer]") {
  TempDir dir;
  write_text(dir / "wide.csv", "Red,,Blue,\nX,Y,X,Y\n2,0.20,3,0.21\n10,0.24,30,0.27\n50,0.31,,\n");
  write_text(dir / "wide.toml", "name = \"fig5\"\ntitle = \"Figure 5\"\nsource = \"test\"\nsynthetic = true\n"
                                "materials = \"steel / steel\"\nEprime = \"113.7 GPa\"\nrho = \"12.7 mm\"\n"
                                "sigma = \"1.2 um\"\nm = 0.083\n[webplotdigitizer]\nx = \"load [N]\"\n"
                                "y = \"contact_radius [mm]\"\n");
  const CliResult imp = run_roughsphere("datasets import --csv " + q(dir / "wide.csv") + " --meta " + q(dir / "wide.toml") +
                                        " --out " + q(dir / "w.h5"));
  INFO(imp.err);
  REQUIRE(imp.exit_code == 0);
  CHECK_THAT(imp.out, Contains("2 set(s), 2 imported"));
  const CliResult list = run_roughsphere("datasets list --json " + q(dir / "w.h5"));
  const auto sets = nlohmann::json::parse(list.out).at("files").at(0).at("sets");
  REQUIRE(sets.size() == 2);
  CHECK(sets.at(0).at("name") == "fig5-Blue");
  CHECK(sets.at(0).at("point_count") == 2);
  CHECK(sets.at(1).at("name") == "fig5-Red");
  CHECK(sets.at(1).at("point_count") == 3);
  // E' given directly is the one shown (and used).
  const auto s = nlohmann::json::parse(run_roughsphere("datasets show " + q(dir / "w.h5") + " --set fig5-Red --json").out);
  CHECK(s.at("Eprime_Pa") == 113.7e9);
  CHECK(s.at("E1_Pa").is_null());
}

TEST_CASE("implausible values are accepted with a warning naming the likely unit slip", "[cli][plausibility]") {
  // 12.7 m is a sphere no rig holds; the warning names 12.7mm. The solve still runs (exit 0).
  const CliResult rho = run_roughsphere("solve --rho 12.7 --Eprime 112GPa --sigma 1.2um --F 50N");
  CHECK(rho.exit_code == 0);
  CHECK_THAT(rho.err, Contains("--rho 12.7 is 12.7 m") && Contains("did you mean 12.7mm?"));
  const CliResult sigma = run_roughsphere("solve --rho 12.7mm --Eprime 112GPa --sigma 0.2mm --F 50N");
  CHECK_THAT(sigma.err, Contains("--sigma 0.2mm is 0.0002 m") && Contains("did you mean 0.2um?"));
  const CliResult load = run_roughsphere("solve --rho 12.7mm --Eprime 112GPa --sigma 1.2um --F 5000kN");
  CHECK_THAT(load.err, Contains("--F 5000kN") && Contains("above 1 MN") && Contains("did you mean 5000N?"));
  // Plausible values: no warning.
  const CliResult fine = run_roughsphere("solve --rho 12.7mm --Eprime 112GPa --sigma 1.2um --F 50N");
  CHECK(fine.err.find("warning") == std::string::npos);

  TempDir dir;
  write_text(dir / "p.csv", "load [N], contact_radius [mm]\n2, 0.2\n10, 0.24\n");
  write_text(dir / "m.toml", "name = \"slip\"\ntitle = \"t\"\nsource = \"s\"\nsynthetic = true\nmaterials = \"m\"\n"
                             "Eprime = \"113.7 GPa\"\nrho = 12.7\nsigma = \"1.2 um\"\nm = 0.083\n");
  const CliResult imp = run_roughsphere("datasets import --csv " + q(dir / "p.csv") + " --meta " + q(dir / "m.toml") +
                                        " --out " + q(dir / "s.h5"));
  CHECK(imp.exit_code == 0);
  CHECK_THAT(imp.err, Contains("rho = 12.7 is 12.7 m") && Contains("did you mean 12.7mm?"));
}

TEST_CASE("fit --correlation all keeps the converged fits, lists the others and exits 3", "[cli][fit][partial]") {
  TempDir dir;
  // 20 iterations: on the shipped measurement-style sets the joint Eq. 17/18 fit and Eq. 20's
  // quadrature fit converge, the alternative radius correlation does not (measured: it needs
  // about 30; 200 is the default).
  const CliResult r = run_roughsphere("fit --correlation all --data " + shipped + " --max-iterations 20 --out " +
                                      q(dir / "c.json") + " --json");
  INFO(r.err);
  CHECK(r.exit_code == 3);
  CHECK_THAT(r.err, Contains("try --max-iterations"));
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j.at("written") == true);
  const auto file = nlohmann::json::parse(read_bytes(dir / "c.json"));
  const auto& not_converged = file.at("provenance").at("not_converged");
  std::size_t failed = 0, converged = 0;
  for (const auto& f : j.at("fits")) {
    const bool ok = f.at("usable") == true;
    ok ? ++converged : ++failed;
    bool listed = false;
    for (const auto& n : not_converged) listed = listed || n.at("description") == f.at("description");
    CHECK(listed == !ok);
  }
  REQUIRE(failed > 0);
  REQUIRE(converged > 0);
  CHECK(not_converged.size() == failed);
  CHECK(file.at("provenance").at("max_iterations") == 20);
  // Each entry is one object of names (strings) and counts (numbers), documented in
  // fitting/README.md; the joint fit is named by its correlations, never "all".
  for (const auto& n : not_converged) {
    INFO(n.dump());
    REQUIRE(n.is_object());
    for (const char* key : {"correlation", "description", "status", "termination", "message"})
      CHECK(n.at(key).is_string());
    CHECK(n.at("iterations").is_number_integer());
    CHECK(n.at("correlation") != "all");
    REQUIRE(n.at("kept_at_start").is_array());
    CHECK_FALSE(n.at("kept_at_start").empty());
    for (const auto& name : n.at("kept_at_start")) {
      REQUIRE(name.is_string());
      // A kept coefficient is the fit's own: "alt[0]" for alt, "eq17[1]" for eq17+eq18.
      const std::string prefix = name.get<std::string>().substr(0, name.get<std::string>().find('['));
      CHECK_THAT(n.at("correlation").get<std::string>(), Contains(prefix));
    }
  }
  for (const auto& f : j.at("fits")) CHECK(f.at("correlation") != "all");
  // A fit that did not converge leaves its coefficients at the start (the paper's).
  for (const auto& n : not_converged)
    if (n.at("correlation") == "alt")
      CHECK(file.at("coefficients").at("alt") == nlohmann::json({1.80, 0.31, 0.056, 0.028}));
  // The default limit converges everywhere: exit 0, nothing listed.
  const CliResult ok = run_roughsphere("fit --correlation all --data " + shipped + " --out " + q(dir / "d.json"));
  CHECK(ok.exit_code == 0);
  CHECK(nlohmann::json::parse(read_bytes(dir / "d.json")).at("provenance").at("not_converged").empty());
  CHECK(run_roughsphere("fit --correlation eq18 --data " + shipped + " --max-iterations 0 --out " +
                        q(dir / "e.json")).exit_code == 2);
}

TEST_CASE("fit warns about strongly correlated coefficients, on stderr and in JSON", "[cli][fit][correlation]") {
  TempDir dir;
  // The alternative radius correlation on the shipped sets: alt[0] and alt[3] have r = 0.992
  // (measured), above the 0.99 threshold.
  const CliResult r = run_roughsphere("fit --correlation alt --data " + shipped + " --out " + q(dir / "c.json") + " --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE_FALSE(j.at("warnings").empty());
  CHECK_THAT(r.err, Contains("warning: strongly correlated") && Contains("alt[0] and alt[3]"));
  const auto& pairs = j.at("fits").at(0).at("strong_correlations");
  REQUIRE_FALSE(pairs.empty());
  for (const auto& p : pairs) CHECK(std::abs(p.at("r").get<double>()) > 0.99);
  // Each listed pair is one of the correlation matrix's entries above 0.99, and every such
  // entry is listed.
  const auto& m = j.at("fits").at(0).at("correlation_matrix").at("matrix");
  std::size_t strong = 0;
  for (std::size_t a = 0; a < m.size(); ++a)
    for (std::size_t b = a + 1; b < m.size(); ++b) strong += std::abs(m[a][b].get<double>()) > 0.99;
  CHECK(pairs.size() == strong);
}

TEST_CASE("fit --absolute-sigma is recorded and changes the standard errors by sqrt(reduced chi-square)",
          "[cli][fit][absolute-sigma]") {
  TempDir dir;
  const auto scaled = fit_json("--correlation eq18 --data " + shipped + " --out " + q(dir / "a.json"));
  const auto absolute = fit_json("--correlation eq18 --data " + shipped + " --absolute-sigma --out " + q(dir / "b.json"));
  CHECK_THAT(absolute.at("standard_errors_note").get<std::string>(), Contains("not scaled"));
  const double chi2 = scaled.at("fits").at(0).at("reduced_chi_square").get<double>();
  for (std::size_t k = 0; k < 3; ++k) {
    const double s = scaled.at("fits").at(0).at("coefficients").at(k).at("standard_error").get<double>();
    const double a = absolute.at("fits").at(0).at("coefficients").at(k).at("standard_error").get<double>();
    CHECK(s == Approx(a * std::sqrt(chi2)).epsilon(1e-9));  // the definition of the scaling
  }
  CHECK(nlohmann::json::parse(read_bytes(dir / "b.json")).at("provenance").at("absolute_sigma") == true);
}
