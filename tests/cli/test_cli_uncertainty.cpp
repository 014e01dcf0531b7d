// `roughsphere solve --u-NAME ... [--uncertainty linear|monte-carlo]`: the "uncertainty" JSON
// object, a hand-derived Hertz case end to end, seeded Monte Carlo, the text lines and refusals.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_cli.hpp"

using roughsphere::test::run_cli;

namespace {
const std::string kCase = " --rho 25mm --Eprime 112GPa --sigma 1um --F 50N";
const char* kOutputs[] = {"P0_Pa", "P0_ratio", "a_L_m", "a_L_ratio", "kappa_m", "kappa_ratio"};
}  // namespace

TEST_CASE("solve --u-F on Hertz: u_a/a = u_F/(3F) (a_H ~ F^(1/3)), relative or absolute alike") {
  for (const std::string u : {"--u-F 4%", "--u-F 2N"}) {
    const auto run = run_cli("solve --model hertz" + kCase + " " + u + " --json");
    INFO(run.err);
    REQUIRE(run.exit_code == 0);
    const auto j = nlohmann::json::parse(run.out);
    const auto& un = j["uncertainty"];
    CHECK(un["method"] == "linear");
    CHECK(un["derivatives"] == "automatic");
    CHECK(un["a_L_m"].get<double>() / j["a_L_m"].get<double>() == Approx(2.0 / 150.0).epsilon(1e-12));
    CHECK(un["inputs"]["F"]["u"].get<double>() == Approx(2.0).epsilon(1e-14));
    CHECK(un["contributions"]["F"]["a_L_m"].get<double>() == Approx(1.0).epsilon(1e-14));
    CHECK(un["P0_ratio"].get<double>() == 0.0);  // 1 by definition for Hertz
  }
}

TEST_CASE("solve --uncertainty monte-carlo: every key, seeded and repeatable, near the linear u") {
  const std::string args = "solve --model compact" + kCase +
                           " --u-sigma 0.5% --u-F 0.5% --uncertainty monte-carlo --samples 4000 --json";
  const auto run = run_cli(args + " --seed 5");
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const auto j = nlohmann::json::parse(run.out);
  const auto& un = j["uncertainty"];
  CHECK(un["method"] == "monte-carlo");
  CHECK(un["samples"] == 4000);
  CHECK(un["seed"] == 5);
  CHECK(un["failed"] == 0);
  CHECK(un["inputs"]["sigma"]["distribution"] == "log-normal");
  const auto linear = nlohmann::json::parse(
      run_cli("solve --model compact" + kCase + " --u-sigma 0.5% --u-F 0.5% --json").out)["uncertainty"];
  for (const char* k : kOutputs) {
    INFO(k);
    const double u = un[k].get<double>(), lo = un["coverage_95"][k][0].get<double>(),
                 hi = un["coverage_95"][k][1].get<double>(), y = j[k].get<double>();
    // 0.5 % inputs: near-linear; the sd of 4000 draws has a 1.1 % standard error (1/sqrt(2M)).
    CHECK(std::abs(u / linear[k].get<double>() - 1.0) < 0.045);
    CHECK(lo < y);
    CHECK(y < hi);
    double share = 0.0;
    for (const auto& [input, c] : un["contributions"].items()) share += c[k].get<double>();
    CHECK(share == Approx(1.0).epsilon(1e-12));
  }
  // Same seed, same draws: byte-identical output; another seed, other draws.
  CHECK(run_cli(args + " --seed 5").out == run.out);
  CHECK(run_cli(args + " --seed 6").out != run.out);
}

TEST_CASE("solve --model full with --u-NAME: central differences, the slope from sigma") {
  const auto run = run_cli("solve --model full --c1 6.27GPa --c2 -0.23" + kCase +
                           " --u-sigma 10% --u-c1 0.5GPa --u-m 0.01 --json");
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const auto un = nlohmann::json::parse(run.out)["uncertainty"];
  CHECK(un["derivatives"] == "central differences");
  // m is Lambert-Fletcher's 0.076 (sigma/1 um)^0.52 = 0.076 here; --u-m is the scatter about it.
  CHECK(un["inputs"]["m"]["value"].get<double>() == Approx(0.076).epsilon(1e-12));
  CHECK(un["inputs"]["c1"]["u"].get<double>() == Approx(0.5e9).epsilon(1e-12));
  // Roughness dominates (10 % on sigma against 8 % on c1, whose exponent in P0' is far smaller).
  CHECK(un["contributions"]["sigma"]["a_L_m"].get<double>() > 0.5);
}

TEST_CASE("solve --u-NAME: the text output lists each output's uncertainty and dominant input") {
  const auto run = run_cli("solve --model compact" + kCase + " --u-sigma 10%");
  REQUIRE(run.exit_code == 0);
  CHECK_THAT(run.out, Catch::Contains("uncertainty (linear, GUM first order; derivatives automatic)"));
  CHECK_THAT(run.out, Catch::Contains("u(a_L_m)") && Catch::Contains("mostly sigma (100 %)"));
}

TEST_CASE("solve --u-NAME: bad uncertainties are refused with exit 2, naming the option") {
  struct Case {
    std::string args, option, says;
  };
  const Case cases[] = {
      {" --u-sigma -1%", "--u-sigma", ">= 0"},
      {" --u-sigma 0.1GPa", "--u-sigma", "length"},
      {" --u-E1 1GPa", "--u-E1", "not an input"},
      {" --u-rho2 1mm", "--u-rho2", "not an input"},
      {" --uncertainty monte-carlo", "--uncertainty", "--u-NAME"},
      {" --u-F 1N --samples 100", "--samples", "monte-carlo only"},
      {" --u-F 1N --uncertainty monte-carlo --samples 5", "--samples", "100..10000000"},
      {" --u-F 1N --uncertainty bayes", "--uncertainty", ""},
  };
  for (const Case& c : cases) {
    const auto run = run_cli("solve --model compact" + kCase + c.args);
    INFO(c.args << "\n" << run.err);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains(c.option) && Catch::Contains(c.says));
  }
}

TEST_CASE("solve --model full|gt --json carries u_num from the grid convergence (GCI)") {
  for (const std::string model : {"full --c1 6.27GPa --c2 -0.23", "gt --mu 10"}) {
    const auto run = run_cli("solve --model " + model + kCase + " --json");
    INFO(model << "\n" << run.err);
    REQUIRE(run.exit_code == 0);
    const auto j = nlohmann::json::parse(run.out);
    const auto& u = j["u_num"];
    REQUIRE(u["gci_method"].is_string());
    CHECK(u["to_standard"] == "u_num = GCI / 1.15 (ASME V&V 20)");
    // The solve's own grid and two coarser ones, ratio about 1.5.
    CHECK(u["grids"][0].get<int>() + 1 == j["nodes"].get<int>());
    CHECK(u["grids"][1].get<double>() == Approx(u["grids"][0].get<double>() / 1.5).margin(0.5));
    // u_num = GCI |f1| / 1.15, and the dimensional outputs share the ratios' relative u.
    const double gci = u["gci"]["a_L_ratio"]["gci_relative"].get<double>();
    CHECK(u["a_L_m"].get<double>() == Approx(gci * j["a_L_m"].get<double>() / 1.15).epsilon(1e-12));
    CHECK(u["a_L_ratio"].get<double>() / j["a_L_ratio"].get<double>() ==
          Approx(u["a_L_m"].get<double>() / j["a_L_m"].get<double>()).epsilon(1e-12));
    // At the default tolerance 1e-3 the numerical uncertainty is well below 0.1 %.
    for (const char* k : kOutputs) CHECK(u[k].get<double>() / std::abs(j[k].get<double>()) < 1e-3);
  }
  // The closed-form models have no grid.
  CHECK_FALSE(nlohmann::json::parse(run_cli("solve --model compact" + kCase + " --json").out).contains("u_num"));
}

TEST_CASE("solve refuses what cannot be a standard uncertainty, one rule with the metadata's") {
  struct Bad {
    std::string args, option, why;
  };
  const std::vector<Bad> cases{
      // 1e300 N on 50 N: the propagation gave inf with exit 0 before.
      {"solve" + kCase + " --u-F 1e300N", "--u-F", "not below the value itself"},
      // 150 %: refused like a metadata [uncertainty] of 100 % or more.
      {"solve" + kCase + " --u-sigma 150%", "--u-sigma", "below 100 %"},
      {"solve" + kCase + " --u-sigma 100%", "--u-sigma", "below 100 %"},
      // The extended model has no propagation yet: said plainly, not blamed on c1, c2, Hmic.
      {"solve --model extended" + kCase + " --Hmic 3GPa --u-sigma 5%", "--model", "not yet for the extended model"},
      // A negative seed would wrap to 2^64 - 1.
      {"solve" + kCase + " --u-sigma 5% --uncertainty monte-carlo --seed -1", "--seed", "not a whole number >= 0"},
  };
  for (const Bad& b : cases) {
    INFO(b.args);
    const auto run = run_cli(b.args);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains(b.option) && Catch::Contains(b.why));
    CHECK(run.err.size() < 400);  // one line, no 300-digit range
  }
  // Just below the value is accepted (u = 49 N on 50 N is a standard uncertainty, if a poor one).
  CHECK(run_cli("solve" + kCase + " --u-F 49N").exit_code == 0);
  // Monte Carlo's 95 % interval carries the output's unit in the text.
  const auto mc = run_cli("solve" + kCase + " --u-sigma 5% --uncertainty monte-carlo --samples 200");
  REQUIRE(mc.exit_code == 0);
  const auto at = mc.out.find("u(a_L_m)");
  REQUIRE(at != std::string::npos);
  const std::string line = mc.out.substr(at, mc.out.find('\n', at) - at);
  CHECK_THAT(line, Catch::Contains("95 % [") && Catch::Contains("] m"));
}

TEST_CASE("solve: the closed forms mark contacts outside their ranges, never converged") {
  // tau = rho / a_H below 1 (a contact wider than the radius): compact outside_validity, exit 3.
  const auto tau = run_cli("solve --rho 1mm --Eprime 1GPa --sigma 1um --F 2000N --json");
  INFO(tau.err);
  REQUIRE(tau.exit_code == 3);
  const auto j = nlohmann::json::parse(tau.out);
  CHECK(j["status"] == "outside_validity");
  CHECK(j["tau"].get<double>() < 1.0);
  CHECK_THAT(j["message"].get<std::string>(), Catch::Contains("tau"));
  // c1/E' = 0.3 GPa / 112 GPa = 0.0027, below the extended model's fitted 0.005.
  const auto ext = run_cli("solve --model extended" + kCase + " --Hmic 0.3GPa --json");
  REQUIRE(ext.exit_code == 3);
  CHECK_THAT(nlohmann::json::parse(ext.out)["message"].get<std::string>(), Catch::Contains("c1/E'"));
  // A subnormal roughness crashed the Greenwood-Tripp solve (exit 139, a breaker's finding): it
  // is refused for every model, naming sigma and the smallest rough value; -0 likewise.
  for (const std::string model : {"gt --mu 5", "compact", "full --Hmic 3GPa"}) {
    const auto tiny = run_cli("solve --model " + model + " --rho 25mm --Eprime 112GPa --sigma 1e-320m --F 50N");
    CHECK(tiny.exit_code == 2);
    CHECK_THAT(tiny.err, Catch::Contains("--sigma") && Catch::Contains("at least 1e-30 m"));
  }
  CHECK(run_cli("solve --rho 25mm --Eprime 112GPa --sigma -0m --F 50N").exit_code == 2);
  // GN is a force unit like kN and MN: 0.00005 GN = 50 kN = 5e4 N.
  const auto gn = run_cli("solve --model hertz --rho 25mm --Eprime 112GPa --sigma 1um --F 0.00005GN --json");
  REQUIRE(gn.exit_code == 0);
  CHECK(nlohmann::json::parse(gn.out)["inputs"]["F_N"].get<double>() == Approx(5e4));
}
