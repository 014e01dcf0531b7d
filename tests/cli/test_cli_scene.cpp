// `roughsphere scene run` and `scene envelope` as a user runs them: the JSON contract (model and
// error bound per answer), CSV, forcing a model, no overwrite without --force, and a bad scene
// refused with file, line and key (exit 2) before anything is written.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "run_cli.hpp"
#include "../test_paths.hpp"

using roughsphere::test::run_cli;
namespace fs = std::filesystem;

namespace {
fs::path fresh_dir(const std::string& tag) {
  std::string pattern = (fs::temp_directory_path() / ("roughsphere-scene-" + tag + "-XXXXXX")).string();
  REQUIRE(mkdtemp(pattern.data()));
  return pattern;
}
std::string example(const char* name) { return std::string(roughsphere::test::source_dir()) + "/scenes/examples/" + name; }
std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}
}  // namespace

TEST_CASE("scene run prints every answer with the model that served it and its bound") {
  const auto run = run_cli("scene run " + example("bearing-ball.toml"));
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const auto j = nlohmann::json::parse(run.out);
  REQUIRE(j["results"].size() == 8);  // 5 loads on the first contact, 3 on the second
  std::set<std::string> models;
  for (const auto& r : j["results"]) {
    models.insert(r["model"].get<std::string>());
    CHECK((r["model"] == "hertz" || r["model"] == "compact" || r["model"] == "full"));
    REQUIRE(r["error_bound"].is_number());
    CHECK(r["error_bound"].get<double>() <= r["tolerance"].get<double>());
    CHECK(r["outputs"].contains("a_L_m"));
    CHECK(r["outputs"].contains("kappa_m"));
    CHECK_FALSE(r["outputs"].contains("gamma"));  // not asked for in that scene
  }
  // The example spans the three regimes (the shipped envelope decides which load gets which).
  CHECK(models.size() == 3);
}

TEST_CASE("scene run --model forces one model; --out refuses to overwrite without --force") {
  const fs::path dir = fresh_dir("out");
  const std::string out = (dir / "a.json").string();
  auto run = run_cli("scene run " + example("bearing-ball.toml") + " --model full --out " + out);
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const auto j = nlohmann::json::parse(slurp(out));
  for (const auto& r : j["results"]) CHECK(r["model"] == "full");
  const std::string before = slurp(out);
  run = run_cli("scene run " + example("bearing-ball.toml") + " --out " + out);
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Catch::Contains("--force"));
  CHECK(slurp(out) == before);
  run = run_cli("scene run " + example("bearing-ball.toml") + " --out " + out + " --force");
  CHECK(run.exit_code == 0);
  CHECK(slurp(out) != before);  // automatic choice differs from --model full somewhere
  // The extended model forced: every answer from it, each with its measured bound (or none).
  run = run_cli("scene run " + example("light-load-probe.toml") + " --model extended");
  REQUIRE(run.exit_code == 0);
  const auto x = nlohmann::json::parse(run.out);
  CHECK(x["served_by"].size() == 1);
  CHECK(x["served_by"]["extended"] == x["cases"]);
  for (const auto& r : x["results"]) CHECK(r["model"] == "extended");
  fs::remove_all(dir);
}

TEST_CASE("scene run --out FILE.csv writes one row per contact and load") {
  const fs::path dir = fresh_dir("csv");
  const std::string out = (dir / "a.csv").string();
  const auto run = run_cli("scene run " + example("light-load-probe.toml") + " --out " + out);
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const std::string text = slurp(out);
  CHECK(text.rfind("contact,load_N,alpha,tau,model,error_bound,status,", 0) == 0);
  CHECK(std::count(text.begin(), text.end(), '\n') == 7);  // header + 6 loads
  fs::remove_all(dir);
}

TEST_CASE("a bad scene is refused with file, line and key, and nothing is written") {
  const fs::path dir = fresh_dir("bad");
  const fs::path scene = dir / "bad.toml";
  std::ofstream(scene) << "tolerance = 0.05\noutputs = [\"a_L\"]\n[[contact]]\nsphere = \"bearing_steel\"\n"
                          "flat = \"AISI_305\"\n";
  const std::string out = (dir / "a.json").string();
  const auto run = run_cli("scene run " + scene.string() + " --out " + out);
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Catch::Contains(scene.string() + ":5: contact[0].flat: unknown material 'AISI_305'"));
  CHECK_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

TEST_CASE("forcing Hertz where a profile is asked for is refused before any work") {
  const auto run = run_cli("scene run " + example("thermal-joint.toml") + " --model hertz");
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Catch::Contains("contact[1].outputs"));
  CHECK(run.out.empty());
}

TEST_CASE("scene envelope regenerates the shipped envelope data byte for byte") {
  const fs::path dir = fresh_dir("env");
  const std::string out = (dir / "envelope.json").string();
  const auto run = run_cli("scene envelope --out " + out);
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  CHECK(slurp(out) == slurp(std::string(roughsphere::test::source_dir()) + "/scenes/envelope.json"));
  fs::remove_all(dir);
}
