// `roughsphere fit --data FILE.h5`: the full-model sweep and measurement-style data-set files.
#include <catch2/catch.hpp>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"
#include "../test_paths.hpp"

using roughsphere::test::run_cli;

namespace {
const std::string kData = std::string(roughsphere::test::source_dir()) + "/datasets/data/";
std::string temp_out() {
  char name[] = "/tmp/roughsphere-fit-XXXXXX";
  const int fd = mkstemp(name);
  std::remove(name);  // the fit refuses an existing --out; only the unique name is wanted
  (void)fd;
  return std::string(name) + ".json";
}
}  // namespace

TEST_CASE("Eq. 17 refit on one slice of the shipped sweep lowers the RMS it minimises") {
  const std::string out = temp_out();
  const auto run = run_cli("fit --correlation eq17 --data " + kData + "full-model-sweep.h5 --set \"c2=-0.23,c1/E'=0.05598\" --out " +
                           out + " --json");
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const auto j = nlohmann::json::parse(run.out);
  const auto& fit = j["fits"][0];
  CHECK(fit["points"].get<int>() > 100);  // 7 tau x 26 alpha per slice, less the unconverged
  for (const auto& q : fit["quantities"])
    if (q["quantity"] == "P0_ratio")  // least squares on these residuals cannot end worse than it began
      CHECK(q["after"]["rms_rel"].get<double>() <= q["before"]["rms_rel"].get<double>());
  std::remove(out.c_str());
}

TEST_CASE("fit reads measurement-style data-set files and names unknown slices") {
  const std::string out = temp_out();
  const auto run = run_cli("fit --correlation eq18 --data " + kData + "synthetic-full.h5 --out " + out + " --json");
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  // Every point of the file gives a_L' (the generator measures the radius for every family).
  CHECK(nlohmann::json::parse(run.out)["fits"][0]["points"].get<int>() > 50);
  std::remove(out.c_str());
  const auto unknown = run_cli("fit --correlation eq17 --data " + kData + "full-model-sweep.h5 --set nope --out " + out);
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.err, Catch::Contains("--set") && Catch::Contains("nope"));
}
