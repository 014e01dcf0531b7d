// Bad input end to end: every case exits 2 with a message that names the option or the file, prints
// nothing on stdout, and leaves no output file behind.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "run_cli.hpp"

using roughsphere::test::run_cli;
namespace fs = std::filesystem;

namespace {
const std::string kOk = " --rho 25mm --Eprime 112GPa --sigma 1um --F 50N";
struct Bad {
  std::string args;   ///< after `roughsphere`
  std::string names;  ///< what the message must name
};
}  // namespace

TEST_CASE("at least 40 bad inputs are refused with exit 2 and a message naming the culprit") {
  std::string pattern = (fs::temp_directory_path() / "roughsphere-bad-XXXXXX").string();
  REQUIRE(mkdtemp(pattern.data()));
  const fs::path dir = pattern;
  std::ofstream(dir / "empty.csv").close();
  std::ofstream(dir / "empty.toml").close();
  std::ofstream(dir / "truncated.h5") << "\x89HDF\r\n\x1a\n";  // the HDF5 signature and nothing else
  std::ofstream(dir / "bad.toml") << "description = \"x\"\ntolerance = 0.05\noutputs = [\"a_L\"]\n"
                                     "[[contact]]\nname = \"c\"\nsphere = \"unobtainium\"\nflat = \"aisi_304\"\n"
                                     "radius = \"5mm\"\nsphere_roughness = \"0.1um\"\nflat_roughness = \"1um\"\nloads = [\"10N\"]\n";
  const std::string d = dir.string();
  const std::vector<Bad> cases{
      // values: negative, zero, NaN, inf, absurdly large
      {"solve --rho -25mm --Eprime 112GPa --sigma 1um --F 50N", "--rho"},
      {"solve --rho 0 --Eprime 112GPa --sigma 1um --F 50N", "--rho"},
      {"solve --rho 25mm --Eprime 0GPa --sigma 1um --F 50N", "--Eprime"},
      {"solve --rho 25mm --Eprime nan --sigma 1um --F 50N", "--Eprime"},
      {"solve --rho 25mm --Eprime 112GPa --sigma 1um --F inf", "--F"},
      {"solve --rho 25mm --Eprime 112GPa --sigma 1um --F -5N", "--F"},
      {"solve --rho 25mm --Eprime 112GPa --sigma 1um --F 0N", "--F"},
      {"solve --rho 25mm --Eprime 112GPa --sigma 1um --F 1e30N", "--F"},
      {"solve --rho 1e300 --Eprime 112GPa --sigma 1um --F 50N", "--rho"},
      {"solve --rho 25mm --Eprime 1e308GPa --sigma 1um --F 50N", "--Eprime"},
      {"solve --rho 25mm --Eprime 112GPa --sigma -1um --F 50N", "--sigma"},
      {"solve --rho 25mm --Eprime 112GPa --sigma 1um --F 50N --m -0.1", "--m"},
      {"solve --rho 25mm --Eprime 112GPa --sigma 1um --F 50N --m 1e9", "--m"},
      // units: wrong, misspelt, stacked, in the wrong dimension, a roughness in the wrong unit
      {"solve --rho 25mm --Eprime 112GPa --sigma 1.2uM --F 50N", "--sigma"},
      {"solve --rho '25 mm m' --Eprime 112GPa --sigma 1um --F 50N", "--rho"},
      {"solve --rho 25mm --Eprime 112GPa --sigma 1um --F 50Pa", "--F"},
      {"solve --rho 25mm --Eprime 112N --sigma 1um --F 50N", "--Eprime"},
      {"solve --rho 25mm --Eprime 112GPa --sigma 1.2 --F 50N", "--sigma"},
      {"solve --rho 25mm --Eprime 112GPa --sigma 1um --F 50N --m 0.1mm", "--m"},
      // Poisson's ratio of 0.5 or more
      {"solve --rho 25mm --E1 200GPa --nu1 0.5 --E2 200GPa --nu2 0.3 --sigma 1um --F 50N", "--nu1"},
      {"solve --rho 25mm --E1 200GPa --nu1 0.3 --E2 200GPa --nu2 0.7 --sigma 1um --F 50N", "--nu2"},
      // missing or conflicting options
      {"solve --rho 25mm --rho1 10mm --Eprime 112GPa --sigma 1um --F 50N", "--rho"},
      {"solve" + kOk + " --E1 200GPa", "--Eprime"},
      {"solve --rho 25mm --E1 200GPa --nu1 0.3 --sigma 1um --F 50N", "--E2"},
      {"solve --Eprime 112GPa --sigma 1um --F 50N", "--rho"},
      {"solve --rho 25mm --Eprime 112GPa --sigma 1um", "--F"},
      {"solve --model full" + kOk, "--c1"},
      {"solve --model full" + kOk + " --c1 6GPa --c2 -0.2 --Hmic 3GPa", "--Hmic"},
      {"solve --model full" + kOk + " --c1 6.27GPa --c2 0.5", "--c2"},
      {"solve --model full" + kOk + " --Hmic 3GPa --tolerance 0", "--tolerance"},
      {"solve --model gt" + kOk, "--mu"},
      {"solve --model gt" + kOk + " --mu -4", "--mu"},
      {"solve --model compact" + kOk + " --mu 4", "--mu"},
      // unknown models and subcommands
      {"solve --model magic" + kOk, "--model"},
      {"frobnicate", "frobnicate"},
      {"fit --correlation eq99 --data x.csv --out " + d + "/c.json", "--correlation"},
      // missing, empty, truncated files; outputs in missing folders
      {"report --no-speed --data " + d + "/missing.h5 --out " + d + "/r1", "missing.h5"},
      {"report --no-speed --data " + d + "/truncated.h5 --out " + d + "/r2", "truncated.h5"},
      {"report --no-speed --out " + d + "/no/such/folder", "no/such"},
      {"fit --correlation eq17 --data " + d + "/empty.csv --out " + d + "/c2.json", "empty.csv"},
      {"fit --correlation eq17 --data " + d + "/truncated.h5 --out " + d + "/c3.json", "truncated.h5"},
      {"datasets import --csv " + d + "/empty.csv --meta " + d + "/empty.toml --out " + d + "/i.h5", "empty"},
      {"datasets show nosuchset", "nosuchset"},
      {"scene run " + d + "/missing.toml", "missing.toml"},
      {"scene run " + d + "/bad.toml --out " + d + "/s.json", "unobtainium"},
      {"sweep --alpha log:0:1:5 --out " + d + "/s.h5", "--alpha"},
      {"sweep --alpha 1,2 --out " + d + "/no/such/s.h5", "no/such"},
      {"solve --model full" + kOk + " --Hmic 3GPa --profile " + d + "/no/such/p.csv", "--profile"},
      {"solve --coefficients " + d + "/missing.json" + kOk, "missing.json"},
  };
  REQUIRE(cases.size() >= 40);
  int refused = 0;
  for (const Bad& bad : cases) {
    const auto run = run_cli(bad.args);
    INFO(bad.args << "\nexit " << run.exit_code << "\nstderr: " << run.err << "\nstdout: " << run.out);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains(bad.names));
    CHECK(run.out.empty());
    refused += run.exit_code == 2 ? 1 : 0;
  }
  // Nothing was written: no outputs, no temporary files left beside them.
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    (void)e;
    ++entries;
  }
  CHECK(entries == 4);  // only the four inputs this test made
  std::printf("bad inputs refused cleanly: %d of %zu\n", refused, cases.size());
  fs::remove_all(dir);
}
