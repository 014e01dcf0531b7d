// `roughsphere report` on the shipped data sets: the CI accuracy gate (exit 0 means every gate
// passed), the files it writes, a failing gate (exit 1), a baseline regression (exit 1) and bad
// input (exit 2).
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"
#include "test_files.hpp"

using roughsphere::test::fresh_dir;
using roughsphere::test::read_bytes;
using roughsphere::test::run_cli;
namespace fs = std::filesystem;

namespace {
nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}
}  // namespace

TEST_CASE("the shipped data sets pass every accuracy gate (the CI gate)") {
  const fs::path dir = fresh_dir("report-gate");
  const auto run = run_cli("report --no-speed --out " + (dir / "out").string());
  INFO(run.out << run.err);
  CHECK(run.exit_code == 0);
  for (const char* f : {"index.html", "summary.json", "summary.md", "gates.junit.xml", "envelope.csv"})
    CHECK(fs::is_regular_file(dir / "out" / f));
  const auto summary = read_json(dir / "out" / "summary.json");
  CHECK(summary["all_gates_passed"] == true);
  // Every shipped set is synthetic, and the report says so in its rows.
  for (const auto& s : summary["sets"]) CHECK(s["synthetic"] == true);
  CHECK_THAT(run.out, Catch::Contains("gates passed"));
  // The paper's claims as measured: Eq. 20, Eqs. 17-18 and the extended model on the shipped
  // sweep, E'/H_mic, and the data RMS against 6.2 % and 7.7 % (synthetic here, and said so).
  const auto& claims = summary["paper_claims"];
  REQUIRE(claims.size() == 6);
  CHECK_THAT(claims[0]["measured"].get<std::string>(), Catch::Contains("4.75 %"));
  CHECK_THAT(claims[2]["claim"].get<std::string>(), Catch::Contains("extended model"));
  CHECK_THAT(claims[4]["measured"].get<std::string>(), Catch::Contains("synthetic"));
  fs::remove_all(dir);
}

TEST_CASE("a gate that the data cannot meet fails the run with exit 1 and names the row") {
  const fs::path dir = fresh_dir("report-fail");
  std::ofstream(dir / "tight.toml") << "[[gate]]\nmodel = \"full\"\nquantity = \"contact_radius\"\n"
                                       "set = \"all\"\nmax_rms = 0.001\n";
  const auto run = run_cli("report --no-speed --gates " + (dir / "tight.toml").string() + " --out " +
                           (dir / "out").string());
  CHECK(run.exit_code == 1);
  // "all" in a gates file is both pooled rows; the shipped sets are synthetic.
  CHECK_THAT(run.out, Catch::Contains("FAIL bound gate: full contact_radius set all-synthetic (synthetic): RMS "));
  CHECK_THAT(run.out, Catch::Contains("gate from " + (dir / "tight.toml").string()));
  fs::remove_all(dir);
}

TEST_CASE("a baseline with smaller RMS differences makes the regression gate fail") {
  const fs::path dir = fresh_dir("report-baseline");
  REQUIRE(run_cli("report --no-speed --out " + (dir / "first").string()).exit_code == 0);
  // Pretend an earlier version was much better on every row: the same data now regresses.
  auto summary = read_json(dir / "first" / "summary.json");
  for (auto& c : summary["comparisons"])
    if (c["rms_rel"].is_number()) c["rms_rel"] = c["rms_rel"].get<double>() * 0.5;
  std::ofstream(dir / "better.json") << summary.dump();
  const auto run = run_cli("report --no-speed --baseline " + (dir / "better.json").string() + " --out " +
                           (dir / "second").string());
  CHECK(run.exit_code == 1);
  CHECK_THAT(run.out, Catch::Contains("FAIL baseline gate"));
  // Against its own summary, nothing regresses.
  const auto same = run_cli("report --no-speed --baseline " + (dir / "first" / "summary.json").string() +
                            " --out " + (dir / "third").string());
  CHECK(same.exit_code == 0);
  fs::remove_all(dir);
}

TEST_CASE("report refuses bad input with exit 2 and keeps an earlier report") {
  const fs::path dir = fresh_dir("report-bad");
  CHECK(run_cli("report --no-speed --data " + (dir / "missing.h5").string() + " --out " + (dir / "o").string())
            .exit_code == 2);
  std::ofstream(dir / "garbage.h5") << "not an HDF5 file";
  const auto garbage = run_cli("report --no-speed --data " + (dir / "garbage.h5").string() + " --out " +
                               (dir / "o").string());
  CHECK(garbage.exit_code == 2);
  CHECK_THAT(garbage.err, Catch::Contains("garbage.h5"));
  // An existing, non-empty output folder is not replaced without --force.
  fs::create_directories(dir / "kept");
  std::ofstream(dir / "kept" / "notes.txt") << "mine";
  const auto refused = run_cli("report --no-speed --out " + (dir / "kept").string());
  CHECK(refused.exit_code == 2);
  CHECK_THAT(refused.err, Catch::Contains("--force"));
  CHECK(fs::exists(dir / "kept" / "notes.txt"));
  fs::remove_all(dir);
}
