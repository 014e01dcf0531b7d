// `roughsphere report` with validation gates on the shipped synthetic sets: the full model (their
// truth) passes its V&V 20 gate pooled, Hertz (which ignores roughness: about -55 % on the radius)
// fails its own, and summary.json carries u_val per point and per set. A run that ignored the
// validation gates would exit 0 here.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"
#include "test_files.hpp"

using roughsphere::test::fresh_dir;
using roughsphere::test::run_cli;
namespace fs = std::filesystem;

TEST_CASE("report: a validation gate fails on an established model error and passes its truth") {
  const fs::path dir = fresh_dir("report-validation");
  std::ofstream(dir / "v.toml") << "[[gate]]\nkind = \"validation\"\nmodel = \"full\"\nquantity = \"contact_radius\"\n"
                                   "set = \"all-synthetic\"\nmin_fraction_within = 0.9\n"
                                   "[[gate]]\nkind = \"validation\"\nmodel = \"hertz\"\nquantity = \"contact_radius\"\n"
                                   "set = \"all-synthetic\"\n";
  const auto run = run_cli("report --no-speed --gates " + (dir / "v.toml").string() + " --out " + (dir / "out").string());
  INFO(run.out << run.err);
  CHECK(run.exit_code == 1);
  CHECK_THAT(run.out, Catch::Contains("FAIL validation gate: hertz contact_radius set all-synthetic (synthetic)") &&
                          Catch::Contains("model error established"));
  CHECK_THAT(run.out, !Catch::Contains("FAIL validation gate: full"));

  std::ifstream in(dir / "out" / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  std::size_t validation_gates = 0;
  for (const auto& g : summary["gates"])
    if (g["kind"] == "validation") {
      ++validation_gates;
      CHECK(g["passed"] == (g["model"] == "full"));
    }
  // The two above (the file's full radius row replaces the shipped one) and the shipped
  // gates.toml's full compliance row.
  CHECK(validation_gates == 3);
  bool seen_set = false;
  for (const auto& v : summary["validation"]) {
    CHECK(v.contains("u_val_rel"));
    if (v["set"] == "ss-r25mm-s3um" && v["model"] == "full" && v["quantity"] == "contact_radius") {
      seen_set = true;
      REQUIRE(v["per_point"].size() == 8);
      for (const auto& p : v["per_point"]) CHECK(p["u_val_rel"].get<double>() > 0.0);
      // The shipped sets state every input exact (u_input = 0, not unknown).
      CHECK(v["u_input_rel"] == 0.0);
    }
  }
  CHECK(seen_set);
  fs::remove_all(dir);
}
