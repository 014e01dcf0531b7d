// `roughsphere fit` end to end on small CSV tables: exit codes (0 ok, 2 bad input), the JSON
// report, the coefficients file and its no-clobber rule, and `solve --coefficients` using it.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../cli/run_cli.hpp"
#include "fit_test_support.hpp"
#include "temp_dir.hpp"

using namespace roughsphere;
using roughsphere::test::run_cli;
using roughsphere::test::TempDir;

namespace {

/// Set A follows Eq. 17 exactly with coefficients {1.2, 0.1}; set B with the paper's {1.37, 0.075}.
std::string two_set_csv() {
  CorrelationCoefficients a;
  a.eq17[0] = 1.2, a.eq17[1] = 0.1;
  const CorrelationCoefficients b;
  std::ostringstream csv;
  csv.precision(17);
  csv << "# P0' from Eq. 17 at known coefficients\nset,alpha,tau,P0_ratio\n";
  for (double alpha : fitting::log_spaced(0.01, 50.0, 6))
    for (double tau : {30.0, 300.0, 3000.0}) {
      csv << "A," << alpha << ',' << tau << ',' << correlation::p0_ratio_eq17(alpha, tau, a.eq17) << '\n';
      csv << "B," << alpha << ',' << tau << ',' << correlation::p0_ratio_eq17(alpha, tau, b.eq17) << '\n';
    }
  return csv.str();
}

double coefficient_value(const nlohmann::json& fit, const std::string& name) {
  for (const auto& c : fit["coefficients"])
    if (c["name"] == name) return c["value"].get<double>();
  FAIL("no coefficient " << name);
  return 0;
}

}  // namespace

TEST_CASE("fit --json on one set of a CSV returns that set's coefficients and writes the file") {
  TempDir dir;
  const std::string csv = dir.file("points.csv"), out = dir.file("coef.json");
  test::write_text(csv, two_set_csv());
  const auto run = run_cli("fit --correlation eq17 --data '" + csv + "' --set A --out '" + out + "' --json");
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const auto j = nlohmann::json::parse(run.out);
  CHECK(j["written"] == true);
  CHECK(j["usable"] == true);
  CHECK(std::string(j["standard_errors_note"]).find("2*final_cost/(m-n)") != std::string::npos);
  const auto& fit = j["fits"].at(0);
  CHECK(fit["points"] == 18);  // set A only
  CHECK(fit["termination"] == "CONVERGENCE");
  CHECK(coefficient_value(fit, "eq17[0]") == Approx(1.2).margin(1e-8));
  CHECK(coefficient_value(fit, "eq17[1]") == Approx(0.1).margin(1e-8));
  // Before = the paper's coefficients, which set A does not follow.
  CHECK(fit["quantities"][0]["before"]["max_rel"].get<double>() > 0.01);
  CHECK(fit["quantities"][0]["after"]["max_rel"].get<double>() < 1e-10);

  const auto file = nlohmann::json::parse(test::read_text(out));
  CHECK(file["format"] == "roughsphere-correlation-coefficients");
  CHECK(file["coefficients"]["eq17"][0].get<double>() == Approx(1.2).margin(1e-8));
  CHECK(file["coefficients"]["eq18"][0] == 1.605);  // not fitted: the paper's
  CHECK(file["provenance"]["sets"] == std::vector<std::string>{"A"});
  CHECK(file["provenance"]["data"] == csv);
  const std::string commit = file["provenance"]["git_commit"];
  CHECK((commit == "unknown" || commit.size() == 40));

  SECTION("the file is not overwritten without --force, and is with it") {
    const std::string before = test::read_text(out);
    const auto again = run_cli("fit --correlation eq17 --data '" + csv + "' --set B --out '" + out + "'");
    CHECK(again.exit_code == 2);
    CHECK(again.err.find("--force") != std::string::npos);
    CHECK(test::read_text(out) == before);
    const auto forced =
        run_cli("fit --correlation eq17 --data '" + csv + "' --set B --out '" + out + "' --force");
    INFO(forced.err);
    CHECK(forced.exit_code == 0);
    CHECK(forced.out.find("reduced chi-square") != std::string::npos);  // the table report
    const auto b = nlohmann::json::parse(test::read_text(out));
    CHECK(b["coefficients"]["eq17"][0].get<double>() == Approx(1.37).margin(1e-8));
  }

  SECTION("solve --coefficients uses the fitted Eq. 17") {
    const std::string kCase = " --model compact --rho 25mm --Eprime 112GPa --sigma 1um --F 50N --json";
    const auto s = run_cli("solve" + kCase + " --coefficients '" + out + "'");
    INFO(s.err);
    REQUIRE(s.exit_code == 0);
    const auto js = nlohmann::json::parse(s.out);
    const double alpha = js["alpha"], tau = js["tau"];
    CHECK(js["P0_ratio"].get<double>() ==
          Approx(1.0 / (1.0 + 1.2 * alpha * std::pow(tau, -0.1))).epsilon(1e-8));
    CHECK(js["coefficients_source"] == out);
    const auto paper = nlohmann::json::parse(run_cli("solve" + kCase).out);
    CHECK(std::abs(paper["P0_ratio"].get<double>() - js["P0_ratio"].get<double>()) > 1e-3);
    CHECK(run_cli("solve" + kCase + " --coefficients '" + dir.file("none.json") + "'").exit_code == 2);
  }
}

TEST_CASE("fit: bad input exits 2 with a message naming it, and writes nothing") {
  TempDir dir;
  const std::string out = dir.file("c.json");
  auto fit_csv = [&](const std::string& text, const std::string& extra = "") {
    test::write_text(dir.file("d.csv"), text);
    return run_cli("fit --correlation eq17 --data '" + dir.file("d.csv") + "' --out '" + out + "'" + extra);
  };
  auto r = fit_csv("alpha,tau,P0_ratio\n0.1,100,0.9\nnan,100,0.8\n0.3,200,0.7\n");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("line 3, column alpha") != std::string::npos);
  r = fit_csv("alpha,tau,P0_ratio\n0.1,100,0.9\n0.1,200,0.8\n0.1,300,0.7\n");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("two distinct alpha") != std::string::npos);
  r = fit_csv("alpha,tau,P0_ratio\n0.1,100,0.9\n0.2,200,0.8\n");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("too few points") != std::string::npos);
  r = fit_csv(two_set_csv(), " --set C");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("'C' is not a set") != std::string::npos);
  r = fit_csv(two_set_csv(), " --loss l2");
  CHECK(r.exit_code == 2);
  CHECK_FALSE(std::filesystem::exists(out));
  r = run_cli("fit --correlation eq18 --out '" + out + "'");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--data") != std::string::npos);
}

TEST_CASE("fit --correlation eq20 needs no data: it fits Eq. 19's quadrature") {
  TempDir dir;
  const auto run = run_cli("fit --correlation eq20 --quadrature-points 40 --out '" +
                           dir.file("c.json") + "' --json");
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const auto j = nlohmann::json::parse(run.out);
  CHECK(j["fits"][0]["points"] == 40);
  CHECK(j["provenance"]["data"] == "Eq. 19 quadrature");
  // The refit lowers the RMS relative difference from the paper's coefficients.
  const auto& q = j["fits"][0]["quantities"][0];
  CHECK(q["after"]["rms_rel"].get<double>() < q["before"]["rms_rel"].get<double>());
}

TEST_CASE("fit: undetermined coefficients exit 3 and write no file") {
  // See test_fit_degenerate.cpp: P0' ~ 1e-7 leaves Eq. 20's c1, c2 undetermined.
  TempDir dir;
  std::string csv = "P0_ratio,omega_b_edge_ratio\n";
  for (int i = 1; i <= 6; ++i) csv += std::to_string(i) + "e-7,0.2" + std::to_string(i) + "\n";
  test::write_text(dir.file("d.csv"), csv);
  const auto run = run_cli("fit --correlation eq20 --data '" + dir.file("d.csv") + "' --out '" +
                           dir.file("c.json") + "' --json");
  CHECK(run.exit_code == 3);
  const auto j = nlohmann::json::parse(run.out);
  CHECK(j["written"] == false);
  CHECK(j["fits"][0]["covariance_available"] == false);
  CHECK_FALSE(std::filesystem::exists(dir.file("c.json")));
}
