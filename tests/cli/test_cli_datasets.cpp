// `roughsphere datasets ...` end to end: import (table and WebPlotDigitizer), export round trip,
// list/show with alpha and tau, refusals with file and line (exit 2), no overwrite without
// --force, corrupt files, and the generator's reproducibility.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "datasets_cli_runner.hpp"
#include "../test_paths.hpp"

using namespace roughsphere::test;
using Catch::Matchers::Contains;

namespace {

const std::string examples = std::string(roughsphere::test::source_dir()) + "/datasets/examples/";
const std::string table_csv = shell_quote(examples + "example-table.csv");
const std::string table_meta = shell_quote(examples + "example-table.toml");
const std::string wpd_csv = shell_quote(examples + "example-wpd.csv");
const std::string wpd_meta = shell_quote(examples + "example-wpd.toml");

std::string q(const std::filesystem::path& p) { return shell_quote(p.string()); }

// alpha = sigma (16 rho E'^2 / (9 F^2))^(1/3) and tau = (4 E' rho^2 / (3 F))^(1/3)
// (docs/equations.md sec. 2), for the examples' specimen: steel on steel (E = 207 GPa, nu = 0.3),
// rho = 12.7 mm, sigma = 1 um.
const double Eprime = 207e9 / (2 * (1 - 0.09));
double alpha_of(double F) { return 1e-6 * std::cbrt(16 * 12.7e-3 * Eprime * Eprime / (9 * F * F)); }
double tau_of(double F) { return std::cbrt(4 * Eprime * 12.7e-3 * 12.7e-3 / (3 * F)); }

}  // namespace

TEST_CASE("datasets import + list: both example formats, alpha and tau ranges", "[cli][datasets]") {
  TempDir dir;
  const auto h5 = dir / "examples.h5";
  const CliResult imp = run_roughsphere("datasets import --csv " + table_csv + " --meta " + table_meta +
                                        " --csv " + wpd_csv + " --meta " + wpd_meta + " --out " + q(h5));
  INFO(imp.err);
  REQUIRE(imp.exit_code == 0);
  CHECK_THAT(imp.out, Contains("2 set(s)"));

  const CliResult list = run_roughsphere("datasets list --json " + q(h5));
  REQUIRE(list.exit_code == 0);
  const auto j = nlohmann::json::parse(list.out);
  const auto& sets = j.at("files").at(0).at("sets");
  REQUIRE(sets.size() == 2);
  const auto& table = sets.at(0);
  CHECK(table.at("name") == "example-illustrative-table");
  CHECK(table.at("synthetic") == true);
  CHECK(table.at("point_count") == 6);
  CHECK(table.at("quantities") == nlohmann::json({"contact_radius", "compliance"}));
  CHECK_THAT(table.at("source").get<std::string>(), Contains("not a measurement"));
  // Loads 2 to 100 N: alpha falls and tau falls with load.
  CHECK(table.at("alpha").at("max").get<double>() == Approx(alpha_of(2)).epsilon(1e-9));
  CHECK(table.at("alpha").at("min").get<double>() == Approx(alpha_of(100)).epsilon(1e-9));
  CHECK(table.at("tau").at("max").get<double>() == Approx(tau_of(2)).epsilon(1e-9));
  CHECK(table.at("tau").at("min").get<double>() == Approx(tau_of(100)).epsilon(1e-9));
  const auto& wpd = sets.at(1);
  CHECK(wpd.at("quantities") == nlohmann::json({"contact_radius"}));
  CHECK(wpd.at("load_N").at("min").get<double>() == 2.0131);

  const CliResult text = run_roughsphere("datasets list " + q(h5));
  REQUIRE(text.exit_code == 0);
  CHECK_THAT(text.out, Contains("example-illustrative-wpd") && Contains("synthetic") && Contains("6 pts"));

  const CliResult show = run_roughsphere("datasets show " + q(h5) + " --set example-illustrative-table --json");
  REQUIRE(show.exit_code == 0);
  const auto s = nlohmann::json::parse(show.out);
  CHECK(s.at("points").size() == 6);
  CHECK(s.at("points").at(2).at("load_N") == 10.0);
  CHECK(s.at("points").at(2).at("contact_radius_m") == 0.236e-3);  // "0.236 mm", exactly the nearest double
  CHECK(s.at("points").at(2).at("compliance_m") == 2.31e-6);
  CHECK(s.at("points").at(2).at("alpha").get<double>() == Approx(alpha_of(10)).epsilon(1e-9));
  CHECK(s.at("c2") == -0.23);
  CHECK(s.at("mu").is_null());

  const CliResult missing = run_roughsphere("datasets show " + q(h5) + " --set no-such-set");
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.err, Contains("no set named 'no-such-set'"));
  // The old form `show NAME FILE` is refused with the new one (issue 12).
  const CliResult old_form = run_roughsphere("datasets show example-illustrative-table " + q(h5));
  CHECK(old_form.exit_code == 2);
  CHECK_THAT(old_form.err, Contains("datasets show [FILE...] --set example-illustrative-table"));
}

TEST_CASE("datasets export then import reproduces the file exactly", "[cli][datasets][roundtrip]") {
  TempDir dir;
  const auto first = dir / "first.h5";
  REQUIRE(run_roughsphere("datasets import --csv " + table_csv + " --meta " + table_meta + " --out " + q(first))
              .exit_code == 0);
  const auto csv = dir / "exported.csv";
  const auto meta = dir / "exported.toml";
  const CliResult exp = run_roughsphere("datasets export " + q(first) + " --csv " + q(csv) + " --meta " + q(meta));
  INFO(exp.err);
  REQUIRE(exp.exit_code == 0);
  const auto second = dir / "second.h5";
  const CliResult imp = run_roughsphere("datasets import --csv " + q(csv) + " --meta " + q(meta) + " --out " + q(second));
  INFO(imp.err);
  REQUIRE(imp.exit_code == 0);
  // Same sets give the same bytes; the store writes no timestamps.
  CHECK(read_bytes(first) == read_bytes(second));
  // Exported numbers are the SI values in shortest round-trip form: "0.236 mm" -> 0.000236.
  CHECK_THAT(read_bytes(csv), Contains("\n10,0.000236,1e-05,2.31e-06\n"));

  // Export refuses to overwrite, and writes to stdout with "-".
  const CliResult again = run_roughsphere("datasets export " + q(first) + " --csv " + q(csv));
  CHECK(again.exit_code == 2);
  CHECK_THAT(again.err, Contains(csv.string()) && Contains("--force"));
  // A new CSV with an existing metadata file: refused before either is written (no half export).
  const auto fresh_csv = dir / "fresh.csv";
  const CliResult half = run_roughsphere("datasets export " + q(first) + " --csv " + q(fresh_csv) + " --meta " + q(meta));
  CHECK(half.exit_code == 2);
  CHECK_THAT(half.err, Contains(meta.string()) && Contains("--force"));
  CHECK_FALSE(std::filesystem::exists(fresh_csv));
  const CliResult out = run_roughsphere("datasets export " + q(first) + " --csv -");
  CHECK(out.exit_code == 0);
  CHECK(out.out == read_bytes(csv));
}

TEST_CASE("datasets import refuses bad input with exit 2, file and line", "[cli][datasets]") {
  TempDir dir;
  const auto h5 = dir / "out.h5";
  const auto bad_csv = dir / "bad.csv";
  write_text(bad_csv, "load [N], contact_radius [mm]\n1, 0.2\n2, 0.3x\n");
  CliResult r = run_roughsphere("datasets import --csv " + q(bad_csv) + " --meta " + table_meta + " --out " + q(h5));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains(bad_csv.string() + ":3: cell '0.3x' in column 'contact_radius' is not a number"));

  write_text(bad_csv, "load [N], contact_radius [inch]\n1, 0.2\n");
  r = run_roughsphere("datasets import --csv " + q(bad_csv) + " --meta " + table_meta + " --out " + q(h5));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains(bad_csv.string() + ":1: column 'contact_radius': unknown unit 'inch'"));

  const auto bad_meta = dir / "bad.toml";
  write_text(bad_meta, read_bytes(examples + "example-table.toml").replace(
                           read_bytes(examples + "example-table.toml").find("nu2 = 0.3"), 9, "nu2 = 3"));
  r = run_roughsphere("datasets import --csv " + table_csv + " --meta " + q(bad_meta) + " --out " + q(h5));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains(bad_meta.string() + ":11: nu2 = "));
  CHECK_FALSE(std::filesystem::exists(h5));

  r = run_roughsphere("datasets import --csv " + table_csv + " --csv " + wpd_csv + " --meta " + table_meta +
                      " --out " + q(h5));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("give one --meta per --csv"));
  CHECK(dir.entries() == 2);  // bad.csv and bad.toml: nothing was written
}

TEST_CASE("datasets import: duplicate names, --append and --force", "[cli][datasets]") {
  TempDir dir;
  const auto h5 = dir / "store.h5";
  REQUIRE(run_roughsphere("datasets import --csv " + table_csv + " --meta " + table_meta + " --out " + q(h5))
              .exit_code == 0);
  const std::string before = read_bytes(h5);

  CliResult r = run_roughsphere("datasets import --csv " + wpd_csv + " --meta " + wpd_meta + " --out " + q(h5));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains(h5.string()) && Contains("not overwritten") && Contains("--append"));
  CHECK(read_bytes(h5) == before);

  // The same metadata twice in one run, and a name already in the file.
  r = run_roughsphere("datasets import --csv " + wpd_csv + " --meta " + wpd_meta + " --csv " + wpd_csv +
                      " --meta " + wpd_meta + " --out " + q(dir / "twice.h5"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains(examples + "example-wpd.toml:4: duplicate set name 'example-illustrative-wpd'"));
  r = run_roughsphere("datasets import --append --csv " + table_csv + " --meta " + table_meta + " --out " + q(h5));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("example-table.toml:3: duplicate set name 'example-illustrative-table': already in " +
                             h5.string()));
  CHECK(read_bytes(h5) == before);

  r = run_roughsphere("datasets import --append --csv " + wpd_csv + " --meta " + wpd_meta + " --out " + q(h5));
  INFO(r.err);
  CHECK(r.exit_code == 0);
  const auto list = nlohmann::json::parse(run_roughsphere("datasets list --json " + q(h5)).out);
  CHECK(list.at("files").at(0).at("sets").size() == 2);

  r = run_roughsphere("datasets import --force --csv " + wpd_csv + " --meta " + wpd_meta + " --out " + q(h5));
  CHECK(r.exit_code == 0);
  CHECK(nlohmann::json::parse(run_roughsphere("datasets list --json " + q(h5)).out)
            .at("files").at(0).at("sets").size() == 1);
  CHECK(dir.entries() == 1);
}

TEST_CASE("datasets list/validate on a corrupt or truncated file: exit 2 naming it, no crash",
          "[cli][datasets][corrupt]") {
  TempDir dir;
  const auto good = dir / "good.h5";
  REQUIRE(run_roughsphere("datasets import --csv " + table_csv + " --meta " + table_meta + " --out " + q(good))
              .exit_code == 0);
  const std::string bytes = read_bytes(good);
  const auto truncated = dir / "truncated.h5";
  write_text(truncated, bytes.substr(0, bytes.size() / 2));
  const auto text = dir / "text.h5";
  write_text(text, "not hdf5\n");
  for (const auto& bad : {truncated, text}) {
    for (const char* command : {"list", "validate"}) {
      const CliResult r = run_roughsphere(std::string("datasets ") + command + " " + q(bad));
      INFO(command << " " << bad << ": " << r.err);
      CHECK(r.exit_code == 2);
      CHECK_THAT(r.err, Contains(bad.string()));
      CHECK(r.err.size() < 600);  // one message, not an HDF5 error stack
    }
  }
  const CliResult ok = run_roughsphere("datasets validate " + q(good));
  CHECK(ok.exit_code == 0);
  CHECK_THAT(ok.out, Contains("ok " + good.string() + " (1 data sets)"));
}

TEST_CASE("datasets generate: reproducible bytes, provenance, no overwrite", "[cli][datasets][generator]") {
  TempDir dir;
  std::filesystem::create_directories(dir / "a");
  std::filesystem::create_directories(dir / "b");
  // An unknown truth model is refused, naming the available ones, and writes nothing.
  CliResult r = run_roughsphere("datasets generate --truth fancy --out " + q(dir / "a"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("unknown truth model 'fancy'") && Contains("compact") && Contains("full"));
  CHECK(std::filesystem::is_empty(dir / "a"));
  r = run_roughsphere("datasets generate --truth compact --out " + q(dir / "a"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  REQUIRE(run_roughsphere("datasets generate --truth compact --out " + q(dir / "b")).exit_code == 0);
  const auto a = dir / "a" / "synthetic-compact.h5";
  CHECK(read_bytes(a).size() > 10000);
  CHECK(read_bytes(a) == read_bytes(dir / "b" / "synthetic-compact.h5"));

  const auto j = nlohmann::json::parse(run_roughsphere("datasets list --json " + q(a)).out);
  const auto& sets = j.at("files").at(0).at("sets");
  CHECK(sets.size() >= 10);
  double alpha_min = 1e9, alpha_max = 0;
  for (const auto& s : sets) {
    CHECK(s.at("synthetic") == true);
    CHECK_THAT(s.at("source").get<std::string>(),
               Contains("truth model: compact") && Contains("master seed 20050701") && Contains("set seed 0x"));
    alpha_min = std::min(alpha_min, s.at("alpha").at("min").get<double>());
    alpha_max = std::max(alpha_max, s.at("alpha").at("max").get<double>());
  }
  CHECK(alpha_min < 0.01);
  CHECK(alpha_max > 18);

  r = run_roughsphere("datasets generate --truth compact --out " + q(dir / "a"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("not overwritten"));
  r = run_roughsphere("datasets generate --truth compact --seed 7 --force --out " + q(dir / "a"));
  CHECK(r.exit_code == 0);
  CHECK(read_bytes(a) != read_bytes(dir / "b" / "synthetic-compact.h5"));
  r = run_roughsphere("datasets generate --truth nonsense --out " + q(dir / "a"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("unknown truth model 'nonsense' (available: compact"));
}

TEST_CASE("datasets list with no files reads the data folder", "[cli][datasets]") {
  TempDir dir;
  REQUIRE(run_roughsphere("datasets import --csv " + table_csv + " --meta " + table_meta + " --out " +
                          q(dir / "one.h5")).exit_code == 0);
  const CliResult r = run_roughsphere("datasets list --json", "ROUGHSPHERE_DATA_DIR=" + q(dir.path()));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(nlohmann::json::parse(r.out).at("files").size() == 1);
  const CliResult none = run_roughsphere("datasets list", "ROUGHSPHERE_DATA_DIR=" + q(dir / "absent"));
  CHECK(none.exit_code == 2);
  CHECK_THAT(none.err, Contains("data folder does not exist"));
}

TEST_CASE("an export from the shipped data names the file, not this machine's data folder", "[cli][datasets]") {
  // The CSV's comment once held the data folder's absolute path (the build tree's or the
  // installation's), which means nothing where the exported file is read.
  const CliResult out = run_roughsphere("datasets export --set sc-r12.7mm-s1.5um --csv -");
  REQUIRE(out.exit_code == 0);
  const std::string first_line = out.out.substr(0, out.out.find('\n'));
  CHECK(first_line.rfind("# set 'sc-r12.7mm-s1.5um' exported from synthetic-full.h5 (shipped data) by roughsphere ", 0) == 0);
  CHECK(out.out.find(roughsphere::test::source_dir()) == std::string::npos);
}
