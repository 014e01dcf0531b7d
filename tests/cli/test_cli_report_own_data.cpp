// `roughsphere report` on a user's own sets (issue 12): a set with one quantity (radius only,
// compliance only) gets a whole report; the shipped gates still apply to the shipped sets beside
// it; measured and synthetic sets are pooled apart; a baseline missing a set fails unless
// --allow-missing names it. The sets are built by the test from the shipped synthetic sets
// (own_data_fixtures.hpp), never invented.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "own_data_fixtures.hpp"
#include "run_cli.hpp"
#include "test_files.hpp"

using namespace roughsphere::test;
namespace fs = std::filesystem;

namespace {
nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}
std::string q(const fs::path& p) { return "'" + p.string() + "'"; }
}  // namespace

TEST_CASE("report on a set with one quantity, either one, writes the whole report and says what is absent") {
  const fs::path dir = fresh_dir("report-one-quantity");
  for (const auto& [keep, absent] : {std::pair{Keep::radius_only, "compliance"}, std::pair{Keep::compliance_only, "contact radius"}}) {
    const std::string name = keep == Keep::radius_only ? "mine-radius" : "mine-compliance";
    INFO(name);
    const fs::path h5 = fixture_file(dir, "synthetic-full.h5", "ss-r12.7mm-s1.2um", name, keep, true);
    const fs::path out = dir / ("out-" + name);
    const auto run = run_cli("report --no-speed --data " + q(h5) + " --out " + q(out));
    INFO(run.out << run.err);
    CHECK(run.exit_code == 0);  // was exit 4: gnuplot refused an empty compliance plot
    for (const char* f : {"index.html", "summary.json", "summary.md", "gates.junit.xml", "predictions.csv"})
      CHECK(fs::is_regular_file(out / f));
    const std::string html = read_bytes(out / "index.html");
    CHECK_THAT(html, Catch::Contains(std::string("no ") + absent + " data"));
    const auto summary = read_json(out / "summary.json");
    for (const auto& g : summary["gates"]) {
      INFO(g.dump());
      // The absent quantity's pooled gates are skipped, never a pass measured over nothing.
      if (g["points"] == 0) CHECK(g["skipped"] == true);
      CHECK(g["set"] != "all");
    }
    // Every row of predictions.csv is the set's one quantity, in SI, labelled measured.
    std::ifstream csv(out / "predictions.csv");
    std::string line;
    std::getline(csv, line);
    CHECK(line.rfind("set,kind,model,quantity,load_N", 0) == 0);
    int rows = 0;
    while (std::getline(csv, line)) {
      ++rows;
      CHECK_THAT(line, Catch::StartsWith(name + ",measured,"));
      CHECK_THAT(line, Catch::Contains(keep == Keep::radius_only ? ",contact_radius," : ",compliance,"));
    }
    CHECK(rows == 8 * 4);  // 8 points through hertz, compact, extended and full (the set gives c1, c2)
  }
  fs::remove_all(dir);
}

TEST_CASE("the shipped gates apply to the shipped sets beside a user's set; measured and synthetic pool apart") {
  const fs::path dir = fresh_dir("report-beside-shipped");
  const fs::path mine = fixture_file(dir, "synthetic-full.h5", "ss-r100mm-s0.5um", "mine-beside", Keep::radius_only, true);
  const fs::path d = shipped_data();
  const auto run = run_cli("report --no-speed --data " + q(mine) + " --data " + q(d / "synthetic-full.h5") +
                           " --data " + q(d / "synthetic-greenwood-tripp.h5") + " --out " + q(dir / "out"));
  INFO(run.out << run.err);
  CHECK(run.exit_code == 0);  // was 6 failures: datasets/data/gates.toml was applied only without --data
  const auto summary = read_json(dir / "out" / "summary.json");
  bool shipped_row_seen = false, measured_pool = false, synthetic_pool = false;
  for (const auto& g : summary["gates"]) {
    if (g["set"] == "sc-r25mm-s6um" && g["quantity"] == "compliance") {
      shipped_row_seen = true;
      CHECK(g["limit"].get<double>() == Approx(0.15));  // the shipped known departure
      CHECK_THAT(g["origin"].get<std::string>(), Catch::EndsWith("datasets/data/gates.toml"));
    }
    if (g["set"] == "all-measured" && g["quantity"] == "contact_radius") measured_pool = g["points"] == 8;
    if (g["set"] == "all-synthetic" && g["quantity"] == "contact_radius") synthetic_pool = g["synthetic"] == true;
  }
  CHECK(shipped_row_seen);
  CHECK(measured_pool);  // the user's 8 points alone
  CHECK(synthetic_pool);
  // Figures of the measured set are not labelled synthetic.
  const std::string md = read_bytes(dir / "out" / "summary.md");
  CHECK_THAT(md, Catch::Contains("| mine-beside (measured) | compact | contact_radius |"));
  CHECK_THAT(md, !Catch::Contains("mine-beside (synthetic)"));

  // The same user set alone: the shipped gates' loosened rows are not applied to it.
  const auto alone = run_cli("report --no-speed --data " + q(mine) + " --out " + q(dir / "alone"));
  CHECK(alone.exit_code == 0);
  // The summary is held in a variable: a range-for over read_json(...)["gates"] would iterate a
  // temporary that is destroyed before the loop body (ASan: heap-use-after-free).
  const auto alone_summary = read_json(dir / "alone" / "summary.json");
  for (const auto& g : alone_summary["gates"])
    CHECK_THAT(g["origin"].get<std::string>(), !Catch::Contains("gates.toml"));
  fs::remove_all(dir);
}

TEST_CASE("a user's gate naming a set that is not in the run fails clearly, with the file named") {
  const fs::path dir = fresh_dir("report-unknown-set");
  const fs::path mine = fixture_file(dir, "synthetic-full.h5", "ss-r12.7mm-s1.2um", "mine", Keep::both, true);
  std::ofstream(dir / "mine.toml.gates") << "[[gate]]\nmodel = \"compact\"\nquantity = \"contact_radius\"\n"
                                             "set = \"mnie\"\nmax_rms = 0.05\n";
  const auto run = run_cli("report --no-speed --data " + q(mine) + " --gates " + q(dir / "mine.toml.gates") +
                           " --out " + q(dir / "out"));
  INFO(run.out << run.err);
  CHECK(run.exit_code == 1);
  CHECK_THAT(run.out, Catch::Contains("FAIL bound gate: compact contact_radius set mnie: ") &&
                          Catch::Contains("set mnie is not in this run") && Catch::Contains("mine.toml.gates"));
  CHECK_THAT(run.out, !Catch::Contains("0.00 %"));
  fs::remove_all(dir);
}

TEST_CASE("a baseline missing set or quantity fails unless --allow-missing names it; an empty baseline is refused") {
  const fs::path dir = fresh_dir("report-missing");
  const fs::path both = fixture_file(dir, "synthetic-full.h5", "ss-r12.7mm-s1.2um", "mine-a", Keep::both, true);
  const fs::path other = fixture_file(dir, "synthetic-full.h5", "ss-r25mm-s3um", "mine-b", Keep::both, true);
  REQUIRE(run_cli("report --no-speed --data " + q(both) + " --data " + q(other) + " --out " + q(dir / "base"))
              .exit_code == 0);
  const fs::path baseline = dir / "base" / "summary.json";
  // Dropping one of the two sets: exit 1, a line naming the set and its baseline value.
  const auto dropped = run_cli("report --no-speed --data " + q(both) + " --baseline " + q(baseline) + " --out " +
                               q(dir / "dropped"));
  INFO(dropped.out << dropped.err);
  CHECK(dropped.exit_code == 1);
  CHECK_THAT(dropped.out, Catch::Contains("FAIL baseline gate: compact contact_radius set mine-b (measured): baseline RMS ") &&
                              Catch::Contains("set mine-b is not in this run"));
  const auto allowed = run_cli("report --no-speed --data " + q(both) + " --baseline " + q(baseline) +
                               " --allow-missing mine-b --out " + q(dir / "allowed"));
  INFO(allowed.out);
  CHECK(allowed.exit_code == 0);
  // A quantity dropped from a set: only SET/QUANTITY or SET excuses it.
  const fs::path radius_only = fixture_file(dir, "synthetic-full.h5", "ss-r12.7mm-s1.2um", "mine-a", Keep::radius_only, true);
  const std::string base_args = "report --no-speed --data " + q(radius_only) + " --data " + q(other) + " --baseline " + q(baseline);
  CHECK(run_cli(base_args + " --out " + q(dir / "q1")).exit_code == 1);
  CHECK(run_cli(base_args + " --allow-missing mine-a/contact_radius --out " + q(dir / "q2")).exit_code == 1);
  CHECK(run_cli(base_args + " --allow-missing mine-a/compliance --out " + q(dir / "q3")).exit_code == 0);
  const auto bad = run_cli(base_args + " --allow-missing mine-a/radius --out " + q(dir / "q4"));
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("--allow-missing") && Catch::Contains("radius"));
  // A baseline with nothing in it cannot vouch for anything.
  std::ofstream(dir / "empty.json") << "{\"comparisons\": []}";
  const auto empty = run_cli("report --no-speed --data " + q(both) + " --baseline " + q(dir / "empty.json") +
                             " --out " + q(dir / "e"));
  CHECK(empty.exit_code == 2);
  CHECK_THAT(empty.err, Catch::Contains("empty.json") && Catch::Contains("no comparisons"));
  fs::remove_all(dir);
}
