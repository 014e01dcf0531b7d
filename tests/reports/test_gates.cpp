// Error statistics and accuracy gates: bounds, known departures, baseline regressions, files.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include "roughsphere/reports/gates.hpp"
#include "roughsphere/reports/report_data.hpp"
#include "roughsphere/reports/writers.hpp"

using namespace roughsphere::reports;

namespace {
Comparison make(const std::string& set, Quantity q, std::vector<double> measured,
                std::vector<double> predicted) {
  Comparison c;
  c.set = set;
  c.model = "compact";
  c.quantity = q;
  c.measured = measured;
  c.predicted = predicted;
  for (std::size_t i = 0; i < measured.size(); ++i) {
    c.alpha.push_back(0.1 * (i + 1));
    c.tau.push_back(100.0);
    c.load_N.push_back(1.0);
    c.solved.push_back(true);
  }
  compute_statistics(c);
  return c;
}

std::string write_temp(const std::string& text) {
  char name[] = "/tmp/roughsphere-gates-XXXXXX.toml";
  const int fd = mkstemps(name, 5);
  std::FILE* f = fdopen(fd, "w");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  return name;
}
}  // namespace

TEST_CASE("RMS and max relative differences follow their definitions") {
  // Relative differences +10 %, -10 %, +20 %: RMS = sqrt((0.01 + 0.01 + 0.04)/3), max = 0.2.
  const Comparison c = make("s", Quantity::contact_radius, {1, 2, 5}, {1.1, 1.8, 6});
  CHECK(c.stats.rms_rel == Approx(std::sqrt(0.06 / 3)).epsilon(1e-14));
  CHECK(c.stats.max_rel == Approx(0.2).epsilon(1e-14));
  CHECK(c.stats.worst_alpha == Approx(0.3));
  CHECK(c.stats.points == 3);
}

TEST_CASE("default gates: the paper's bounds per set and pooled, for the compact model") {
  std::vector<Comparison> rows{make("good", Quantity::contact_radius, {1, 1}, {1.05, 0.96}),
                               make("bad", Quantity::contact_radius, {1, 1}, {1.10, 0.90})};
  rows.push_back(pool(rows, "compact", Quantity::contact_radius, false));
  const auto outcomes = evaluate_gates(default_gates(), rows, nullptr);
  int failed = 0, passed = 0;
  for (const auto& o : outcomes) {
    if (o.row.quantity != Quantity::contact_radius) continue;
    (o.passed ? passed : failed)++;
    if (o.row.set == "good") CHECK(o.passed);
    if (o.row.set == "bad") CHECK_FALSE(o.passed);  // RMS 10 % > 6.2 %
    if (o.row.set == "all-measured") CHECK_FALSE(o.passed);  // sqrt((.0025+.0016+.01+.01)/4) = 7.9 %
    if (o.row.set == "all-synthetic") CHECK(o.skipped);  // no synthetic set: nothing to gate
  }
  CHECK(passed == 2);  // "good" and the skipped all-synthetic row
  CHECK(failed == 2);
}

TEST_CASE("a gates file gives a set its own bound with a reason, and refuses one without") {
  std::vector<Comparison> rows{make("gt-family", Quantity::contact_radius, {1, 1}, {1.10, 0.90})};
  const std::string good = write_temp(
      "[[gate]]\nmodel = \"compact\"\nquantity = \"contact_radius\"\nset = \"gt-family\"\n"
      "max_rms = 0.12\nreason = \"elastic asperities: different physics\"\n");
  const GateTable table = merge_gates_file(default_gates(), good);
  const auto outcomes = evaluate_gates(table, rows, nullptr);
  bool seen = false;
  for (const auto& o : outcomes)
    if (o.row.set == "gt-family") {
      seen = true;
      CHECK(o.passed);
      CHECK(o.row.known_departure());
    }
  CHECK(seen);

  const std::string no_reason = write_temp(
      "[[gate]]\nmodel = \"compact\"\nquantity = \"contact_radius\"\nset = \"x\"\nmax_rms = 0.2\n");
  CHECK_THROWS_WITH(merge_gates_file(default_gates(), no_reason), Catch::Contains("reason"));
  const std::string typo = write_temp(
      "[[gate]]\nmodel = \"compact\"\nquantity = \"contact_radius\"\nset = \"x\"\nmax_rns = 0.2\n");
  CHECK_THROWS_WITH(merge_gates_file(default_gates(), typo),
                    Catch::Contains("unknown key 'max_rns'") && Catch::Contains("5 | max_rns"));  // file, line, key
  const std::string bad_quantity = write_temp(
      "[[gate]]\nmodel = \"compact\"\nquantity = \"radius\"\nset = \"x\"\nmax_rms = 0.05\n");
  CHECK_THROWS_WITH(merge_gates_file(default_gates(), bad_quantity), Catch::Contains("radius"));
  // A syntax error on line 3 (the shared TOML parse, datasets::parse_toml_text): file and line.
  const std::string syntax = write_temp("[[gate]]\nmodel = \"compact\"\nquantity = = \"radius\"\n");
  CHECK_THROWS_WITH(merge_gates_file(default_gates(), syntax),
                    Catch::StartsWith(syntax + ":3: TOML syntax error"));
  for (const auto& f : {good, no_reason, typo, bad_quantity, syntax}) std::remove(f.c_str());
}

TEST_CASE("the baseline gate catches a regression that stays within the absolute bound") {
  // 3 % RMS now, 2 % in the baseline: inside 6.2 %, but more than 2 % * 1.05 + 0.2 pp = 2.3 %.
  std::vector<Comparison> rows{make("s", Quantity::contact_radius, {1, 1}, {1.03, 0.97})};
  BaselineRms baseline{{baseline_key("s", "compact", Quantity::contact_radius), {0.02, false}}};
  bool regression_seen = false;
  for (const auto& o : evaluate_gates(default_gates(), rows, &baseline)) {
    if (o.kind == "bound" && o.row.set == "s") CHECK(o.passed);
    if (o.kind == "baseline") {
      regression_seen = true;
      CHECK_FALSE(o.passed);
      CHECK(o.limit == Approx(0.02 * 1.05 + 0.002));
    }
  }
  CHECK(regression_seen);
  // The same RMS as the baseline passes.
  BaselineRms same{{baseline_key("s", "compact", Quantity::contact_radius), {0.03, false}}};
  for (const auto& o : evaluate_gates(default_gates(), rows, &same))
    if (o.kind == "baseline") CHECK(o.passed);
}

TEST_CASE("summary.json round-trips as a baseline, and JUnit has one testcase per gate") {
  ReportData r;
  r.generator = "test";
  r.comparisons = {make("s", Quantity::compliance, {1, 1}, {1.01, 0.99})};
  r.gates = evaluate_gates(default_gates(), r.comparisons, nullptr);
  const std::string path = write_temp(summary_json(r).dump());
  const BaselineRms b = read_baseline(path);
  CHECK(b.at(baseline_key("s", "compact", Quantity::compliance)).rms_rel == Approx(0.01));
  std::remove(path.c_str());
  const std::string xml = junit_xml(r);
  std::size_t cases = 0;
  for (std::size_t at = xml.find("<testcase"); at != std::string::npos; at = xml.find("<testcase", at + 1)) ++cases;
  CHECK(cases == r.gates.size());
}

TEST_CASE("measured and synthetic points are pooled apart, never under one label") {
  Comparison measured = make("rig", Quantity::contact_radius, {1, 1}, {1.10, 0.90});  // RMS 10 %
  Comparison synthetic = make("gen", Quantity::contact_radius, {1, 1}, {1.01, 0.99});  // RMS 1 %
  synthetic.synthetic = true;
  const std::vector<Comparison> rows{measured, synthetic};
  const Comparison m = pool(rows, "compact", Quantity::contact_radius, false);
  const Comparison s = pool(rows, "compact", Quantity::contact_radius, true);
  CHECK(m.set == "all-measured");
  CHECK_FALSE(m.synthetic);
  CHECK(m.stats.points == 2);
  CHECK(m.stats.rms_rel == Approx(0.10));  // the measured set alone
  CHECK(s.set == "all-synthetic");
  CHECK(s.synthetic);
  CHECK(s.stats.rms_rel == Approx(0.01));
}

TEST_CASE("a gate for a set that is not in the run fails and says so, unless --allow-missing names it") {
  std::vector<Comparison> rows{make("present", Quantity::contact_radius, {1, 1}, {1.01, 0.99})};
  GateTable table = default_gates();
  GateRow typo;
  typo.set = "presnet";
  typo.max_rms = 0.05;
  typo.origin = "mine.toml";
  add_or_replace(table, typo);
  GateRow no_compliance;
  no_compliance.set = "present";
  no_compliance.quantity = Quantity::compliance;
  no_compliance.max_rms = 0.05;
  add_or_replace(table, no_compliance);
  for (const auto& o : evaluate_gates(table, rows, nullptr)) {
    if (o.row.set == "presnet") {
      CHECK_FALSE(o.passed);
      CHECK_THAT(describe(o), Catch::Contains("set presnet is not in this run") && Catch::Contains("mine.toml"));
      CHECK_THAT(describe(o), !Catch::Contains("0.00 %"));
    }
    if (o.row.set == "present" && o.row.quantity == Quantity::compliance) {
      CHECK_FALSE(o.passed);
      CHECK_THAT(o.note, Catch::Contains("set present has no compliance data"));
    }
    // The pooled compliance rows have no data at all: skipped, not failed, and say why.
    if (is_pooled(o.row.set) && o.row.quantity == Quantity::compliance) {
      CHECK(o.skipped);
      CHECK_THAT(o.note, Catch::Contains("compliance data"));
    }
  }
  AllowMissing allow{{"presnet", "present/compliance"}};
  for (const auto& o : evaluate_gates(table, rows, nullptr, allow)) CHECK(o.passed);
}

TEST_CASE("a baseline key missing from the run fails the baseline gate unless allowed") {
  std::vector<Comparison> rows{make("kept", Quantity::contact_radius, {1, 1}, {1.02, 0.98})};
  BaselineRms baseline{{baseline_key("kept", "compact", Quantity::contact_radius), {0.02, false}},
                       {baseline_key("dropped", "compact", Quantity::contact_radius), {0.03, false}},
                       {baseline_key("kept", "compact", Quantity::compliance), {0.04, false}}};
  int failed = 0;
  for (const auto& o : evaluate_gates(default_gates(), rows, &baseline)) {
    if (o.kind != "baseline") continue;
    if (!o.passed) ++failed;
    if (o.row.set == "dropped") CHECK_THAT(describe(o), Catch::Contains("set dropped is not in this run") &&
                                                           Catch::Contains("baseline RMS 3.00 %") &&
                                                           Catch::Contains("--allow-missing dropped"));
    if (o.row.set == "kept" && o.row.quantity == Quantity::contact_radius) {
      CHECK(o.passed);
      // 2 % both times; limit 2 % * 1.05 + 0.2 pp = 2.30 %.
      CHECK_THAT(describe(o), Catch::Contains("baseline RMS 2.00 %") && Catch::Contains("new RMS 2.00 %") &&
                                  Catch::Contains("limit 2.30 %") && Catch::Contains("margin 5 %"));
    }
  }
  CHECK(failed == 2);
  AllowMissing allow{{"dropped", "kept/compliance"}};
  for (const auto& o : evaluate_gates(default_gates(), rows, &baseline, allow))
    if (o.kind == "baseline") CHECK(o.passed);
  // Allowing the other quantity does not excuse this one.
  AllowMissing wrong{{"dropped", "kept/contact_radius"}};
  failed = 0;
  for (const auto& o : evaluate_gates(default_gates(), rows, &baseline, wrong)) failed += o.passed ? 0 : 1;
  CHECK(failed == 1);
  CHECK_THROWS_WITH(check_allow_missing_entry("kept/radius"), Catch::Contains("'radius'"));
  CHECK_THROWS(check_allow_missing_entry(""));
  CHECK_NOTHROW(check_allow_missing_entry("kept/compliance"));
}

TEST_CASE("a baseline with no comparisons is refused; an old 'all' row is read as all-synthetic") {
  const std::string empty = write_temp("{\"comparisons\": []}");
  CHECK_THROWS_WITH(read_baseline(empty), Catch::Contains("no comparisons"));
  // An older report pooled every set as "all"; when every set was synthetic, it is all-synthetic.
  const std::string old = write_temp(
      R"({"sets": [{"name": "a", "synthetic": true}, {"name": "b", "synthetic": true}],
          "comparisons": [{"set": "all", "model": "compact", "quantity": "compliance", "rms_rel": 0.05, "synthetic": true},
                          {"set": "a", "model": "compact", "quantity": "compliance", "rms_rel": 0.04, "synthetic": true}]})");
  const BaselineRms b = read_baseline(old);
  CHECK(b.count(baseline_key("all-synthetic", "compact", Quantity::compliance)) == 1);
  CHECK(b.count(baseline_key("all", "compact", Quantity::compliance)) == 0);
  // A mixed one cannot be compared: dropped, and the notes say so.
  const std::string mixed = write_temp(
      R"({"sets": [{"name": "a", "synthetic": true}, {"name": "b", "synthetic": false}],
          "comparisons": [{"set": "all", "model": "compact", "quantity": "compliance", "rms_rel": 0.05},
                          {"set": "a", "model": "compact", "quantity": "compliance", "rms_rel": 0.04}]})");
  std::vector<std::string> notes;
  const BaselineRms m = read_baseline(mixed, &notes);
  CHECK(m.size() == 1);
  REQUIRE(notes.size() == 1);
  CHECK_THAT(notes[0], Catch::Contains("mix measured and synthetic"));
  for (const auto& f : {empty, old, mixed}) std::remove(f.c_str());
}

TEST_CASE("JUnit carries the run's time and timestamp, and each case says measured or synthetic") {
  ReportData r;
  r.started_utc = "2026-12-16T14:05:09Z";
  r.elapsed_seconds = 12.5;
  r.comparisons = {make("rig", Quantity::contact_radius, {1, 1}, {1.10, 0.90})};
  r.comparisons.push_back(pool(r.comparisons, "compact", Quantity::contact_radius, false));
  r.gates = evaluate_gates(default_gates(), r.comparisons, nullptr);
  const std::string xml = junit_xml(r);
  CHECK_THAT(xml, Catch::Contains("timestamp=\"2026-12-16T14:05:09Z\"") && Catch::Contains("time=\"12.500\""));
  CHECK_THAT(xml, Catch::Contains("bound compact contact_radius rig (measured)"));
  CHECK_THAT(xml, Catch::Contains("bound compact contact_radius all-measured (measured)"));
  CHECK_THAT(xml, Catch::Contains("<skipped message=\"compact compliance set all-synthetic"));
  CHECK_THAT(xml, Catch::Contains("<failure message=\"compact contact_radius set rig (measured): RMS 10.00 % &gt; limit 6.20 %"));
}

TEST_CASE("default gates sit exactly at the paper's 6.2 % (radius) and 7.7 % (compliance)") {
  // One-point sets, so each set's RMS is its one relative difference. The paper's RMS differences
  // against experiments (Bahrami et al. 2005, abstract and Sec. 6; tests/reference/README.md):
  // 6.2 % for the contact radius, 7.7 % for the compliance. A point 0.01 percentage points inside
  // a bound passes and one 0.01 points outside fails, so a bound moved by more than that (either
  // way) fails this test.
  const std::vector<Comparison> rows{make("radius-in", Quantity::contact_radius, {1}, {1.0619}),
                                     make("radius-out", Quantity::contact_radius, {1}, {1.0621}),
                                     make("compliance-in", Quantity::compliance, {1}, {0.9231}),
                                     make("compliance-out", Quantity::compliance, {1}, {0.9229})};
  std::map<std::string, bool> passed;
  std::map<std::string, double> limit;
  for (const auto& o : evaluate_gates(default_gates(), rows, nullptr))
    if (o.kind == "bound" && o.points == 1) {  // the per-set rows (pooled rows hold 2 points)
      passed[o.row.set] = o.passed;
      limit[o.row.set] = o.limit;
    }
  CHECK(passed.at("radius-in"));
  CHECK_FALSE(passed.at("radius-out"));
  CHECK(passed.at("compliance-in"));
  CHECK_FALSE(passed.at("compliance-out"));
  CHECK(limit.at("radius-in") == 0.062);
  CHECK(limit.at("compliance-in") == 0.077);
}

TEST_CASE("a baseline gate fails when points, or solved points, fall below the baseline's, naming both counts") {
  // Baseline: 5 points, all solved, RMS 2 % (each point +-2 %). summary.json round trip, so the
  // counts are read as a user's saved baseline gives them.
  ReportData r;
  r.generator = "test";
  r.comparisons = {make("mine", Quantity::contact_radius, {1, 1, 1, 1, 1}, {1.02, 0.98, 1.02, 0.98, 1.02})};
  const std::string path = write_temp(summary_json(r).dump());
  const BaselineRms baseline = read_baseline(path);
  std::remove(path.c_str());
  const BaselineRow& row = baseline.at(baseline_key("mine", "compact", Quantity::contact_radius));
  REQUIRE(row.points == std::size_t{5});
  REQUIRE(row.solved == std::size_t{5});

  auto baseline_outcome = [&](const std::vector<Comparison>& now, const AllowMissing& allow = {}) {
    for (const auto& o : evaluate_gates(default_gates(), now, &baseline, allow))
      if (o.kind == "baseline") return o;
    FAIL("no baseline row");
    return GateOutcome{};
  };
  // 3 of the 5 no longer solve; the 2 left still give RMS 2 %, inside the margin: the RMS alone passes.
  Comparison dropped = make("mine", Quantity::contact_radius, {1, 1, 1, 1, 1}, {1.02, 0.98, 1.02, 0.98, 1.02});
  dropped.solved = {true, true, false, false, false};
  dropped.unsolved_reason = {"", "", "not_converged", "outside_validity", "outside_validity"};
  compute_statistics(dropped);
  REQUIRE(dropped.stats.rms_rel == Approx(0.02));
  const GateOutcome o = baseline_outcome({dropped});
  CHECK_FALSE(o.passed);
  CHECK_THAT(describe(o), Catch::Contains("contact_radius set mine") &&
                              Catch::Contains("solved points: baseline 5, new 2") &&
                              Catch::Contains("unsolved now: 1 not_converged, 2 outside_validity") &&
                              Catch::Contains("--allow-missing mine"));
  CHECK(o.baseline_solved == std::size_t{5});
  CHECK(o.points == 2);
  // Fewer points in the set (3 of 5 rows deleted) fails too.
  const GateOutcome fewer = baseline_outcome({make("mine", Quantity::contact_radius, {1, 1, 1}, {1.02, 0.98, 1.02})});
  CHECK_FALSE(fewer.passed);
  CHECK_THAT(describe(fewer), Catch::Contains("points: baseline 5, new 3"));
  CHECK_THAT(describe(fewer), !Catch::Contains("solved points"));  // the rows gone explain it
  // Named by --allow-missing: passes, and still says so.
  const GateOutcome allowed = baseline_outcome({dropped}, AllowMissing{{"mine/contact_radius"}});
  CHECK(allowed.passed);
  CHECK_THAT(describe(allowed), Catch::Contains("allowed by --allow-missing"));
  // The same 5 points, all solved: passes with no note.
  const GateOutcome same = baseline_outcome(r.comparisons);
  CHECK(same.passed);
  CHECK(same.note.empty());
}

TEST_CASE("a pool in neither run is no failure; a pool in the baseline but missing now fails unless allowed") {
  // Measured sets only, in the baseline and now: the all-synthetic pool exists in neither.
  const std::vector<Comparison> measured{make("mine", Quantity::contact_radius, {1, 1}, {1.02, 0.98}),
                                         pool({make("mine", Quantity::contact_radius, {1, 1}, {1.02, 0.98})},
                                              "compact", Quantity::contact_radius, false)};
  ReportData r;
  r.comparisons = measured;
  const std::string path = write_temp(summary_json(r).dump());
  const BaselineRms baseline = read_baseline(path);
  std::remove(path.c_str());
  CHECK(baseline.count(baseline_key("all-synthetic", "compact", Quantity::contact_radius)) == 0);
  for (const auto& o : evaluate_gates(default_gates(), measured, &baseline)) {
    INFO(describe(o));
    CHECK(o.passed);
    if (o.row.set == "all-synthetic") CHECK(o.skipped);  // the bound gate of an empty pool: skipped
  }
  // A baseline with an all-synthetic pool, and a run without synthetic sets: that fails.
  BaselineRms with_pool = baseline;
  with_pool[baseline_key("all-synthetic", "compact", Quantity::contact_radius)] = {0.01, true, {"gen"}};
  int failed = 0;
  for (const auto& o : evaluate_gates(default_gates(), measured, &with_pool)) {
    if (o.passed) continue;
    ++failed;
    CHECK(o.row.set == "all-synthetic");
    CHECK_THAT(describe(o), Catch::Contains("no synthetic set") && Catch::Contains("--allow-missing all-synthetic"));
  }
  CHECK(failed == 1);
  for (const auto& o : evaluate_gates(default_gates(), measured, &with_pool, AllowMissing{{"all-synthetic"}}))
    CHECK(o.passed);
}

TEST_CASE("unsolved points are counted by reason in the statistics, the gate line and summary.json") {
  Comparison c = make("mine", Quantity::compliance, {1, 1, 1, 1}, {1.01, 0.99, 1.0, 1.0});
  c.model = "compact";
  c.solved = {true, true, false, false};
  c.unsolved_reason = {"", "", "outside_validity", "not_finite"};
  compute_statistics(c);
  CHECK(c.stats.failed_points == 2);
  CHECK(c.stats.failed_by_reason == std::map<std::string, std::size_t>{{"not_finite", 1}, {"outside_validity", 1}});
  CHECK(describe_failures(c.stats) == "1 not_finite, 1 outside_validity");
  // Without reasons (an older caller) the failures still count, as "unknown".
  Comparison bare = c;
  bare.unsolved_reason.clear();
  compute_statistics(bare);
  CHECK(describe_failures(bare.stats) == "2 unknown");
  // The pool keeps the reasons.
  CHECK(describe_failures(pool({c, bare}, "compact", Quantity::compliance, false).stats) ==
        "1 not_finite, 1 outside_validity, 2 unknown");
  ReportData r;
  r.comparisons = {c};
  r.gates = evaluate_gates(default_gates(), r.comparisons, nullptr);
  bool seen = false;
  for (const auto& g : r.gates)
    if (g.row.set == "mine") {
      seen = true;
      CHECK_FALSE(g.passed);
      CHECK_THAT(describe(g), Catch::Contains("2 point(s) could not be solved (1 not_finite, 1 outside_validity)"));
    }
  CHECK(seen);
  const auto j = summary_json(r);
  CHECK(j["comparisons"][0]["failed_by_reason"]["outside_validity"] == 1);
  CHECK(j["comparisons"][0]["failed_by_reason"]["not_finite"] == 1);
  CHECK_THAT(summary_markdown(r), Catch::Contains("(2 failed: 1 not_finite, 1 outside_validity)"));
}
