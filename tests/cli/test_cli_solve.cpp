// `roughsphere solve`: the JSON contract, the exit codes and messages that name the option.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"

using roughsphere::test::run_cli;

namespace {
const std::string kCase = " --rho 25mm --Eprime 112GPa --sigma 1um --F 50N";
}

TEST_CASE("solve --json prints every contract key, in SI units") {
  for (const std::string model : {"hertz", "compact"}) {
    const auto run = run_cli("solve --model " + model + kCase + " --json");
    INFO(run.err);
    REQUIRE(run.exit_code == 0);
    const auto j = nlohmann::json::parse(run.out);
    for (const char* key : {"model", "status", "alpha", "tau", "a_H_m", "P0_H_Pa", "P0_Pa",
                            "P0_ratio", "a_L_m", "a_L_ratio", "gamma", "omega_b_edge_m", "kappa_m",
                            "kappa_ratio"})
      CHECK(j.contains(key));
    CHECK(j["model"] == model);
    CHECK(j["status"] == "converged");
    // a_H = (0.75 F rho / E')^(1/3) for the inputs above, computed here independently.
    CHECK(j["a_H_m"].get<double>() == Approx(std::cbrt(0.75 * 50 * 0.025 / 112e9)).epsilon(1e-12));
    // alpha = sigma rho / a_H^2
    const double aH = j["a_H_m"].get<double>();
    CHECK(j["alpha"].get<double>() == Approx(1e-6 * 0.025 / (aH * aH)).epsilon(1e-12));
  }
}

TEST_CASE("units and body properties give the same answer as effective SI values") {
  const auto si = nlohmann::json::parse(
      run_cli("solve --rho 0.0125 --Eprime 109890109890.1099 --sigma 1e-6 --F 50 --json").out);
  // Two 25 mm spheres (rho = 12.5 mm), two steels 200 GPa / 0.3 (E' = 200/(2*0.91) GPa).
  const auto bodies = nlohmann::json::parse(
      run_cli("solve --rho1 25mm --rho2 25mm --E1 200GPa --nu1 0.3 --E2 200GPa --nu2 0.3 "
              "--sigma 1um --F 50N --json")
          .out);
  CHECK(bodies["P0_ratio"].get<double>() == Approx(si["P0_ratio"].get<double>()).epsilon(1e-12));
  CHECK(bodies["kappa_m"].get<double>() == Approx(si["kappa_m"].get<double>()).epsilon(1e-12));
}

TEST_CASE("the human-readable table names units") {
  const auto run = run_cli("solve --model compact" + kCase);
  REQUIRE(run.exit_code == 0);
  CHECK_THAT(run.out, Catch::Contains("a_L (contact radius)") && Catch::Contains(" m\n"));
}

TEST_CASE("bad inputs exit 2 with a message naming the option") {
  struct Bad {
    std::string args, option;
  };
  const Bad cases[] = {
      {"solve --rho 25mm --Eprime 112GPa --sigma 1.2uM --F 50N", "--sigma"},
      {"solve --rho 25mm --Eprime 112GPa --sigma 1.2 --F 50N", "--sigma"},
      {"solve --rho -25mm --Eprime 112GPa --sigma 1um --F 50N", "--rho"},
      {"solve --rho 25mm --Eprime 112GPa --sigma 1um --F 0N", "--F"},
      {"solve --rho 25mm --Eprime nan --sigma 1um --F 50N", "--Eprime"},
      {"solve --rho 25mm --rho1 10mm --Eprime 112GPa --sigma 1um --F 50N", "--rho"},
      {"solve --rho 25mm --Eprime 112GPa --E1 200GPa --sigma 1um --F 50N", "--Eprime"},
      {"solve --rho 25mm --E1 200GPa --nu1 0.5 --E2 200GPa --nu2 0.3 --sigma 1um --F 50N", "--nu1"},
      {"solve --rho 25mm --E1 200GPa --nu1 0.3 --sigma 1um --F 50N", "--E2"},
      {"solve --Eprime 112GPa --sigma 1um --F 50N", "--rho1"},
      {"solve --model magic --rho 25mm --Eprime 112GPa --sigma 1um --F 50N", "--model"},
      {"solve --rho 25mm --Eprime 112GPa --sigma 1um", "--F"},
      {"solve --rho 25mm --Eprime 112GPa --sigma 1um --F 50N --m 0", "--m"},
      {"frobnicate", "frobnicate"},
  };
  for (const Bad& bad : cases) {
    const auto run = run_cli(bad.args);
    INFO(bad.args << "\nstderr: " << run.err);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains(bad.option));
    CHECK(run.out.empty());
  }
}

TEST_CASE("a result outside the model's validity exits 3 and still prints JSON with the status") {
  const auto run = run_cli("solve --model compact --rho 25mm --Eprime 112GPa --sigma 100um --F 1mN --json");
  CHECK(run.exit_code == 3);
  const auto j = nlohmann::json::parse(run.out);
  CHECK(j["status"] == "outside_validity");
  CHECK_FALSE(j["message"].get<std::string>().empty());
}
