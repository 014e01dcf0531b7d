// Options whose only earlier test could not tell whether they were ignored (issue 18: every CLI
// option has a test that fails if the option were ignored). The audit that found them is
// scripts/option_audit.py; `ctest -R option_audit` keeps every option named by some test.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../test_paths.hpp"
#include "run_cli.hpp"
#include "test_files.hpp"

using Catch::Contains;
using roughsphere::test::fresh_dir;
using roughsphere::test::run_cli;
namespace fs = std::filesystem;

namespace {
const std::string kData = roughsphere::test::source_dir() + "/datasets/data";
const std::string kContact = " --sigma 1um --F 50N";

struct UncertainInput {
  std::string flag;   ///< --u-NAME
  std::string model;  ///< a model that reads the input
  std::string args;   ///< a contact that gives the input a value
};
}  // namespace

TEST_CASE("every solve --u-NAME sets that input's standard uncertainty and gives it a share of the variance",
          "[cli][options][uncertainty]") {
  const std::string eprime = " --rho 25mm --Eprime 112GPa" + kContact;
  const std::string parts = " --rho1 25mm --rho2 50mm --E1 207GPa --nu1 0.3 --E2 120GPa --nu2 0.29" + kContact;
  const std::vector<UncertainInput> inputs{
      {"--u-rho", "compact", eprime},          {"--u-Eprime", "compact", eprime},
      {"--u-sigma", "compact", eprime},        {"--u-F", "compact", eprime},
      {"--u-m", "full", eprime + " --m 0.08 --c1 6.27GPa --c2 -0.23"},  // compact: alpha, tau only
      {"--u-rho1", "compact", parts},          {"--u-rho2", "compact", parts},
      {"--u-E1", "compact", parts},            {"--u-nu1", "compact", parts},
      {"--u-E2", "compact", parts},            {"--u-nu2", "compact", parts},
      {"--u-c1", "full", eprime + " --c1 6.27GPa --c2 -0.23"},
      {"--u-c2", "full", eprime + " --c1 6.27GPa --c2 -0.23"},
      {"--u-Hmic", "full", eprime + " --Hmic 3GPa"},
      {"--u-mu", "gt", eprime + " --mu 4"},
      {"--u-eta", "gt", eprime + " --eta 1e10/m^2 --beta 20um"},
      {"--u-beta", "gt", eprime + " --eta 1e10/m^2 --beta 20um"},
  };
  for (const auto& input : inputs) {
    const std::string name = input.flag.substr(4);  // NAME, the input's key in the JSON
    INFO(input.flag << " with --model " << input.model);
    const auto run = run_cli("solve --model " + input.model + input.args + " " + input.flag + " 4% --json");
    INFO(run.err);
    REQUIRE(run.exit_code == 0);
    const auto un = nlohmann::json::parse(run.out)["uncertainty"];
    const auto& in = un["inputs"][name];
    REQUIRE(in.is_object());
    // 4 % relative: u = 0.04 x value, by the definition of a relative standard uncertainty.
    CHECK(in["u"].get<double>() == Approx(0.04 * std::abs(in["value"].get<double>())).epsilon(1e-12));
    // Every one of these inputs moves the contact radius (a_L ~ F^(1/3) rho^(1/3) / E'^(1/3) at
    // the least; m through the plastic asperities' sigma/m), so its share of the radius variance
    // is positive; ignored, it would be absent.
    REQUIRE(un["contributions"].contains(name));
    CHECK(un["contributions"][name]["a_L_m"].get<double>() > 1e-6);
  }
}

TEST_CASE("every writing command waits --lock-timeout seconds for a held lock, not the default 60",
          "[cli][options][lock]") {
  const fs::path dir = fresh_dir("option-lock");
  const std::string d = dir.string();
  struct Writer {
    std::string args;
    std::string target;  ///< the file (or folder) whose sidecar .NAME.lock the command takes
  };
  const std::string contact = " --rho 25mm --Eprime 112GPa" + kContact;
  const std::vector<Writer> writers{
      {"solve --model full" + contact + " --Hmic 3GPa --nodes 40 --profile " + d + "/p.csv", "p.csv"},
      {"datasets export " + kData + "/synthetic-greenwood-tripp.h5 --set gt-mu4-ss-r12.7mm-s2um --csv " + d + "/x.csv",
       "x.csv"},
      {"datasets generate --truth compact --out " + d, "synthetic-compact.h5"},
      {"fit --correlation eq20 --quadrature-points 20 --out " + d + "/c.json", "c.json"},
      {"sweep --alpha 0.1 --tau 100 --c2 0 --c1-over-Eprime 0.05 --out " + d + "/s.h5", "s.h5"},
      {"report --no-speed --data " + kData + "/synthetic-greenwood-tripp.h5 --out " + d + "/r", "r"},
      {"scene run " + roughsphere::test::source_dir() + "/scenes/examples/light-load-probe.toml --out " + d +
           "/s.json",
       "s.json"},
      {"scene envelope --out " + d + "/e.json", "e.json"},
  };
  for (const auto& w : writers) {
    INFO(w.args);
    const fs::path lock = dir / ("." + w.target + ".lock");
    const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT, 0644);
    REQUIRE(fd >= 0);
    REQUIRE(::flock(fd, LOCK_EX) == 0);  // another writer holds the target
    const auto run = run_cli(w.args + " --lock-timeout 0.2");
    ::close(fd);
    INFO(run.err);
    CHECK(run.exit_code == 2);
    // The message states the wait it gave up after: 0.2 s if the option was read, 60 s if not.
    CHECK_THAT(run.err, Contains("gave up after 0.2 s") && Contains(w.target));
    CHECK_FALSE(fs::exists(dir / w.target));
  }
  fs::remove_all(dir);
}

TEST_CASE("report --no-default-gates-file drops datasets/data/gates.toml's rows for the shipped sets",
          "[cli][options][report]") {
  const fs::path dir = fresh_dir("option-gates");
  // synthetic-full.h5 holds sc-r25mm-s6um, whose compact radius bound gates.toml loosens from the
  // paper's 6.2 % (a copper plate: see the reason in gates.toml).
  const std::string data = " --no-speed --data " + kData + "/synthetic-full.h5";
  auto limit_of = [&](const std::string& extra, const std::string& out) {
    const auto run = run_cli("report" + data + extra + " --out " + (dir / out).string());
    INFO(run.err);
    REQUIRE((run.exit_code == 0 || run.exit_code == 1));
    const auto summary = nlohmann::json::parse(roughsphere::test::read_bytes(dir / out / "summary.json"));
    for (const auto& g : summary["gates"])
      if (g["set"] == "sc-r25mm-s6um" && g["model"] == "compact" && g["quantity"] == "contact_radius")
        return std::make_pair(g["limit"].get<double>(), g["origin"].get<std::string>());
    FAIL("no compact radius gate for sc-r25mm-s6um");
    return std::make_pair(0.0, std::string());
  };
  const auto shipped = limit_of("", "with");
  CHECK_THAT(shipped.second, Contains("gates.toml"));
  CHECK(shipped.first > 0.062);
  const auto defaults = limit_of(" --no-default-gates-file", "without");
  CHECK(defaults.first == 0.062);  // the paper's RMS difference for the contact radius
  CHECK_THAT(defaults.second, !Contains("gates.toml"));
  fs::remove_all(dir);
}

TEST_CASE("report --allow-missing naming no set warns that it allows nothing", "[cli][options][report]") {
  const fs::path dir = fresh_dir("option-allow-missing");
  // A newcomer's typo: "ss-r12.7mm-s1.2mu" is no set of the run, of the gates or of a baseline.
  const auto run = run_cli("report --no-speed --data " + kData + "/synthetic-greenwood-tripp.h5 --allow-missing "
                           "ss-r12.7mm-s1.2mu --out " + (dir / "r").string());
  // (exit 1 is a gate of this GT-only run: the full model departs from GT's compliance, a finding)
  CHECK((run.exit_code == 0 || run.exit_code == 1));
  CHECK_THAT(run.err, Contains("warning: --allow-missing ss-r12.7mm-s1.2mu") && Contains("allows nothing"));
  // A set the gates do name: no warning.
  const auto named = run_cli("report --no-speed --data " + kData + "/synthetic-greenwood-tripp.h5 --allow-missing "
                             "gt-mu4-ss-r12.7mm-s2um --out " + (dir / "r2").string());
  CHECK((named.exit_code == 0 || named.exit_code == 1));
  CHECK_THAT(named.err, !Contains("allows nothing"));
  fs::remove_all(dir);
}

TEST_CASE("report --no-uncertainty leaves u_input unknown instead of propagating the sets' [uncertainty]",
          "[cli][options][report]") {
  const fs::path dir = fresh_dir("option-no-uncertainty");
  // The drawn-inputs family states u(sigma) = 10 %, u(m) = 15 %, u(c1) = 10 % per set.
  const std::string data = " --no-speed --data " + kData + "/synthetic-full-drawn-inputs.h5";
  auto full_u_input = [&](const std::string& extra, const std::string& out) {
    run_cli("report" + data + extra + " --out " + (dir / out).string());  // gates may fail: exit 1
    const auto summary = nlohmann::json::parse(roughsphere::test::read_bytes(dir / out / "summary.json"));
    for (const auto& v : summary["validation"])
      if (v["model"] == "full" && v["quantity"] == "contact_radius" && v["set"] != "all-synthetic")
        return v["u_input_rel"];
    FAIL("no full-model validation row");
    return nlohmann::json();
  };
  const auto with = full_u_input("", "with");
  REQUIRE(with.is_number());
  CHECK(with.get<double>() > 0.0);  // sigma moves the full model's radius
  CHECK(full_u_input(" --no-uncertainty", "without").is_null());
  fs::remove_all(dir);
}
