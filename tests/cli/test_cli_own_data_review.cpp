// Findings of the issue-12 review (a newcomer and a breaker), each through the executable as a
// user meets it: a report output that is a file; `datasets show` and the input uncertainty;
// import plausibility (a radius of 1e300 mm, E1 = 207 MPa for steel, an absolute uncertainty of
// 1 km on a 12.7 mm radius). The sets are exported from the shipped synthetic set
// ss-r12.7mm-s1.2um (own_data_fixtures.hpp), never invented; only the edited values differ.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "own_data_fixtures.hpp"
#include "run_cli.hpp"
#include "test_files.hpp"

using namespace roughsphere::test;
namespace fs = std::filesystem;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

/// Copies the metadata `from` to `to`, each line passed through `edit` (return it unchanged to keep it).
void edit_toml(const fs::path& from, const fs::path& to, const std::function<std::string(const std::string&)>& edit) {
  std::ifstream in(from);
  std::ofstream out(to);
  for (std::string line; std::getline(in, line);) out << edit(line) << "\n";
}

/// The exported fixture (points and metadata of ss-r12.7mm-s1.2um, renamed "mine"): its CSV.
fs::path fixture(const fs::path& dir) {
  return export_fixture(dir, "synthetic-full.h5", "ss-r12.7mm-s1.2um", "mine", Keep::both, true);
}

CliRun import(const fs::path& csv, const fs::path& toml, const fs::path& h5) {
  return run_cli("datasets import --csv " + q(csv) + " --meta " + q(toml) + " --out " + q(h5) + " --force");
}

/// Imports the fixture's CSV with its metadata edited: `key = value` in `table` ("" for the top
/// level, "uncertainty" for [uncertainty]) as NAME.toml into NAME.h5.
CliRun import_with(const fs::path& dir, const fs::path& csv, const std::string& name, const std::string& table,
                   const std::string& key, const std::string& value) {
  const fs::path toml = dir / (name + ".toml");
  edit_toml(dir / "mine.toml", toml, [&, in = std::string()](const std::string& line) mutable {
    if (!line.empty() && line[0] == '[') in = line.substr(1, line.find(']') - 1);
    return in == table && line.rfind(key + " = ", 0) == 0 ? key + " = " + value : line;
  });
  return import(csv, toml, dir / (name + ".h5"));
}

}  // namespace

TEST_CASE("report --out naming an existing file, even an empty one with --force, says a report is a folder") {
  const fs::path dir = fresh_dir("review-report-out-file");
  const fs::path empty = dir / "report.html";
  std::ofstream(empty).close();
  for (const char* force : {"", " --force"}) {
    INFO(force);
    const auto run = run_cli("report --no-speed --data " + q(shipped_data() / "synthetic-greenwood-tripp.h5") +
                             " --out " + q(empty) + force);
    CHECK(run.exit_code == 2);
    // Was "exists and is not empty; pass --force to replace it": wrong (it is empty) and misleading
    // (--force does not replace a file).
    CHECK_THAT(run.err, Catch::Contains("is a file, not a folder") && Catch::Contains("a report is written into a folder"));
    CHECK_THAT(run.err, !Catch::Contains("not empty") && !Catch::Contains("pass --force"));
    CHECK(fs::is_regular_file(empty));  // the user's file is kept
    CHECK(fs::file_size(empty) == 0);
  }
  fs::remove_all(dir);
}

TEST_CASE("datasets show prints the set's input uncertainty ([uncertainty]) as text and JSON") {
  const fs::path dir = fresh_dir("review-show-uncertainty");
  const fs::path csv = fixture(dir);
  // The exported [uncertainty] table is all zeros (the generator's inputs are exact); a user's
  // own gives real ones: 10 % on sigma, 5 um on rho.
  edit_toml(dir / "mine.toml", dir / "u.toml", [](const std::string& line) {
    if (line == "sigma = 0.0") return std::string("sigma = \"10 %\"");
    if (line == "rho = 0.0") return std::string("rho = \"5 um\"");
    return line;
  });
  REQUIRE(import(csv, dir / "u.toml", dir / "u.h5").exit_code == 0);
  const auto text = run_cli("datasets show " + q(dir / "u.h5") + " --set mine");
  INFO(text.out << text.err);
  REQUIRE(text.exit_code == 0);
  CHECK_THAT(text.out, Catch::Contains("input uncertainty:") && Catch::Contains("sigma = 10 %") &&
                           Catch::Contains("rho = 5e-06 m"));
  const auto json = run_cli("datasets show " + q(dir / "u.h5") + " --set mine --json");
  REQUIRE(json.exit_code == 0);
  const auto j = nlohmann::json::parse(json.out);
  const auto& u = j.contains("sets") ? j["sets"][0]["input_uncertainty"] : j["input_uncertainty"];
  CHECK(u["sigma"]["relative"].get<double>() == Approx(0.10));
  CHECK(u["rho"]["absolute"].get<double>() == Approx(5e-6));
  CHECK(u["rho"]["unit"] == "m");
  // A set without the table: unknown, said so (null in JSON), nothing invented.
  edit_toml(dir / "mine.toml", dir / "none.toml", [skip = false](const std::string& line) mutable {
    if (line.rfind("[uncertainty]", 0) == 0) skip = true;
    else if (!line.empty() && line[0] == '[') skip = false;
    return skip ? std::string("") : line;
  });
  REQUIRE(import(csv, dir / "none.toml", dir / "none.h5").exit_code == 0);
  CHECK_THAT(run_cli("datasets show " + q(dir / "none.h5") + " --set mine").out,
             Catch::Contains("input uncertainty: not given (unknown)"));
  const auto none = nlohmann::json::parse(run_cli("datasets show " + q(dir / "none.h5") + " --set mine --json").out);
  CHECK((none.contains("sets") ? none["sets"][0]["input_uncertainty"] : none["input_uncertainty"]).is_null());
  fs::remove_all(dir);
}

TEST_CASE("import: out-of-range values and uncertainties not below their value refused, implausible ones warned") {
  const fs::path dir = fresh_dir("review-import-plausibility");
  const fs::path csv = fixture(dir);
  // 1e300 mm = 1e297 m: outside rho's range (0, 1e4] m of model/parameter_ranges.hpp.
  const auto huge = import_with(dir, csv, "huge", "", "rho", "\"1e300 mm\"");
  CHECK(huge.exit_code == 2);
  CHECK_THAT(huge.err, Catch::Contains("rho = 1e+297 m is outside (0, 10000] m"));
  CHECK_FALSE(fs::exists(dir / "huge.h5"));
  // E1 = 207 MPa: inside E's range (1 kPa to 10 TPa: rubbers are MPa), so accepted, but steel is
  // 207 GPa: warned on stderr, naming the likely slip.
  const auto soft = import_with(dir, csv, "soft", "", "E1", "\"207 MPa\"");
  INFO(soft.err);
  CHECK(soft.exit_code == 0);
  CHECK_THAT(soft.err, Catch::Contains("E1 = 207 MPa is below 1 GPa") && Catch::Contains("did you mean 207 GPa?"));
  CHECK_THAT(soft.err, !Catch::Contains("E2 ="));  // E2 stays 207 GPa: no warning
  // The steel set as exported: no modulus warning.
  const auto steel = import(csv, dir / "mine.toml", dir / "steel.h5");
  CHECK(steel.exit_code == 0);
  CHECK_THAT(steel.err, !Catch::Contains("below 1 GPa"));

  // An absolute uncertainty not below its value is refused, as a relative one of 100 % is.
  // 1 km on rho = 12.7 mm: refused, naming the file, the key, both values and their unit.
  const auto km = import_with(dir, csv, "km", "uncertainty", "rho", "\"1 km\"");
  CHECK(km.exit_code == 2);
  CHECK_THAT(km.err, Catch::Contains("km.toml:") &&
                         Catch::Contains("input uncertainty of rho = 1000 m is not smaller than rho = 0.0127 m"));
  CHECK_FALSE(fs::exists(dir / "km.h5"));
  // The same rule as the relative one: 100 % is refused, so is 12.7 mm on 12.7 mm.
  CHECK(import_with(dir, csv, "equal", "uncertainty", "rho", "\"12.7 mm\"").exit_code == 2);
  CHECK(import_with(dir, csv, "percent", "uncertainty", "rho", "\"100 %\"").exit_code == 2);
  // A load uncertainty above the smallest load (1 N) is refused when the points are read.
  const auto load = import_with(dir, csv, "load", "uncertainty", "load", "\"2 N\"");
  CHECK(load.exit_code == 2);
  CHECK_THAT(load.err, Catch::Contains("input uncertainty of load = 2 N is not smaller than load = 1 N"));
  // A unit of another quantity is refused (a length for a modulus).
  const auto unit = import_with(dir, csv, "unit", "uncertainty", "E1", "\"5 mm\"");
  CHECK(unit.exit_code == 2);
  CHECK_THAT(unit.err, Catch::Contains("uncertainty.E1"));
  // Plausible ones pass: 5 um on 12.7 mm, 2 GPa on 207 GPa.
  CHECK(import_with(dir, csv, "ok", "uncertainty", "rho", "\"5 um\"").exit_code == 0);
  CHECK(import_with(dir, csv, "ok2", "uncertainty", "E1", "\"2 GPa\"").exit_code == 0);
  fs::remove_all(dir);
}
