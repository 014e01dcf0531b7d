// Bad input end to end: every case exits 2 with a message that names the option or the file, prints
// nothing on stdout, and leaves no output file behind.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>
#include <sys/stat.h>

#include "run_cli.hpp"
#include "../test_paths.hpp"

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
  // Coefficients files (issue 13): a sign that gave a negative radius marked converged, a
  // duplicate key (nlohmann keeps the last silently), an unknown key.
  const std::string coefficients_tail =
      "\"eq18\": [1.605, 3.51, 2.51], \"eq18_branch_point\": 0.47, \"eq18_lower_limit\": 0.01, "
      "\"eq20\": [4.79, 3.17, 3.13], \"alt\": [1.8, 0.31, 0.056, 0.028]";
  auto coefficients = [&](const std::string& name, const std::string& eq17, const std::string& extra) {
    std::ofstream(dir / name) << "{\"format\": \"roughsphere-correlation-coefficients\", \"version\": 1, "
                                 "\"coefficients\": {\"eq17\": " << eq17 << ", " << coefficients_tail
                              << extra << "}}";
  };
  coefficients("negative.json", "[-4.18, 0.2]", "");
  coefficients("duplicate.json", "[1.37, 0.075]", ", \"eq17\": [1.0, 0.1]");
  coefficients("unknown.json", "[1.37, 0.075]", ", \"eq99\": [1.0, 0.1]");
  coefficients("upper.json", "[1.37, 0.075]", "");  // valid but for the Eq. 18 override below
  {
    std::ifstream in(dir / "upper.json");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("[1.605, 3.51, 2.51]"), 19, "[1.605, 1.0, 2.51]");
    std::ofstream(dir / "upper.json") << text;
  }
  REQUIRE(mkfifo((dir / "fifo").c_str(), 0600) == 0);  // no writer: a reader must not wait
  std::ofstream(dir / "big.csv") << std::string(4096, '1');
  // Corrupted copies of the shipped envelope: a negative reference tolerance, an error of -1.
  {
    std::ifstream in(roughsphere::test::source_dir() + "/scenes/envelope.json");
    const std::string shipped((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::string tolerance = shipped;
    tolerance.replace(tolerance.find("\"reference_tolerance\": 0.001"), 28, "\"reference_tolerance\": -0.001");
    std::ofstream(dir / "tolerance.json") << tolerance;
    std::string error = shipped;
    const auto row = error.find("[", error.find("\"rows\""));
    const auto sixth = [&] {  // the 6th column (the first Hertz error) of the first row
      std::size_t at = error.find('[', row + 1);
      for (int comma = 0; comma < 5; ++comma) at = error.find(',', at + 1);
      return at + 1;
    }();
    error.replace(sixth, error.find(',', sixth) - sixth, " -1");
    std::ofstream(dir / "error.json") << error;
  }
  std::ofstream(dir / "good.toml") << "tolerance = 0.05\noutputs = [\"a_L\"]\n[[contact]]\nsphere = "
                                      "\"AISI_304\"\nflat = \"AISI_304\"\nradius = \"5mm\"\n"
                                      "sphere_roughness = \"0.1um\"\nflat_roughness = \"1um\"\nloads = [\"10N\"]\n";
  std::ofstream(dir / "percent.toml") << "[[gate]]\nmodel = \"compact\"\nquantity = \"contact_radius\"\n"
                                         "set = \"sc-r25mm-s6um\"\nmax_rms = \"9.5%\"\n";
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
      // issue 13: one table of ranges, checked by solve and sweep before anything runs
      {"solve --rho 25mm --E1 200GPa --nu1 -1 --E2 200GPa --nu2 0.3 --sigma 1um --F 50N", "--nu1"},
      {"solve --model full" + kOk + " --Hmic=-3GPa", "--Hmic"},
      {"solve --model full" + kOk + " --c1 6.27GPa --c2 -0.23 --tolerance 5", "--tolerance"},
      {"sweep --c2 0.5 --out " + d + "/s1.h5", "--c2"},
      {"sweep --tau -5 --out " + d + "/s2.h5", "--tau"},
      {"sweep --alpha 0 --out " + d + "/s3.h5", "--alpha"},
      {"sweep --tolerance 0 --out " + d + "/s4.h5", "--tolerance"},
      {"sweep --tolerance 5 --out " + d + "/s5.h5", "--tolerance"},
      {"sweep --c1-over-Eprime 0 --out " + d + "/s6.h5", "--c1-over-Eprime"},
      // coefficients files checked against their schema
      {"solve --coefficients " + d + "/negative.json" + kOk, "eq17[0] = -4.18 is outside"},
      {"solve --coefficients " + d + "/duplicate.json" + kOk, "duplicate key 'eq17'"},
      {"solve --coefficients " + d + "/unknown.json" + kOk, "unknown key 'coefficients.eq99'"},
      {"solve --coefficients " + d + "/upper.json" + kOk, "a_L' must be > 0"},
      // inputs that are not regular files, or too large: refused before reading, never waited on
      {"scene run " + d, "is a directory"},
      {"scene run " + d + "/fifo", "is a FIFO"},
      {"scene run /dev/zero", "is a character device"},
      {"solve --coefficients " + d + "/fifo" + kOk, "is a FIFO"},
      {"fit --correlation eq17 --data " + d + "/big.csv --out " + d + "/c4.json --max-file-size 1000",
       "--max-file-size"},
      // a gates file with a percentage written as a string (was exit 4: toml11's type error)
      {"report --no-speed --gates " + d + "/percent.toml --out " + d + "/r3", "max_rms must be a number"},
      // a corrupted envelope file is refused, naming the file and the entry
      {"scene run " + d + "/good.toml --envelope " + d + "/tolerance.json", "tolerance.json: reference_tolerance"},
      {"scene run " + d + "/good.toml --envelope " + d + "/error.json", "error.json: rows[0][5] (Hertz error)"},
      {"datasets import --csv /dev/zero --meta " + roughsphere::test::source_dir() +
           "/datasets/examples/example-table.toml --out " + d + "/i2.h5", "/dev/zero"},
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
  CHECK(entries == 14);  // only the 14 inputs this test made
  std::printf("bad inputs refused cleanly: %d of %zu\n", refused, cases.size());
  fs::remove_all(dir);
}

// Issue 13: every input-size limit is enforced where its input is read, named in the message with
// the estimate, and raising it lets the same input through (so the refusal was the limit's).
TEST_CASE("each --max-NAME limit refuses an input over it with exit 2, and raising it lets it run") {
  std::string pattern = (fs::temp_directory_path() / "roughsphere-limits-XXXXXX").string();
  REQUIRE(mkdtemp(pattern.data()));
  const std::string d = pattern;
  const std::string src = roughsphere::test::source_dir();
  const std::string table = " --csv " + src + "/datasets/examples/example-table.csv --meta " + src +
                            "/datasets/examples/example-table.toml";
  const std::string scene = " " + src + "/scenes/examples/bearing-ball.toml";
  struct Limited {
    std::string args;     ///< over the limit as given
    std::string flag;     ///< the limit the message must name, with its value
    std::string raised;   ///< appended: the same run with the limit raised, which must pass it
  };
  const std::vector<Limited> cases{
      {"fit --correlation eq20 --quadrature-points 2000000000 --out " + d + "/q.json",
       "the limit is --max-quadrature-points 100000", ""},
      {"fit --correlation eq20 --quadrature-points 300 --max-quadrature-points 299 --out " + d + "/q1.json",
       "the limit is --max-quadrature-points 299", " --max-quadrature-points 300"},
      {"datasets import" + table + " --out " + d + "/i.h5 --max-rows 3", "the limit is --max-rows 3",
       " --max-rows 1000"},
      {"datasets import" + table + " --out " + d + "/i2.h5 --max-cells 10", "the limit is --max-cells 10",
       " --max-cells 100000"},
      {"datasets validate " + src + "/datasets/data/synthetic-full.h5 --max-rows 5", "the limit is --max-rows 5",
       " --max-rows 100000000"},
      {"scene run" + scene + " --out " + d + "/s.csv --max-contacts 1", "the limit is --max-contacts 1",
       " --max-contacts 1000"},
      {"solve --model full" + kOk + " --Hmic 3GPa --nodes 5000", "the limit is --max-nodes 3000", ""},
      {"solve --model full" + kOk + " --Hmic 3GPa --nodes 20 --max-nodes 19", "the limit is --max-nodes 19",
       " --max-nodes 20"},
      {"sweep --alpha 0.1,1 --tau 10,100 --c2 -0.2 --c1-over-Eprime 0.03 --out " + d + "/sw.h5 --max-rows 3", "the limit is --max-rows 3",
       " --max-rows 4"},
  };
  for (const Limited& c : cases) {
    const auto over = run_cli(c.args);
    INFO(c.args << "\nexit " << over.exit_code << "\nstderr: " << over.err);
    CHECK(over.exit_code == 2);
    CHECK_THAT(over.err, Catch::Contains("would take about"));
    CHECK_THAT(over.err, Catch::Contains(c.flag + "; raise it to run anyway"));
    CHECK(over.out.empty());
    if (c.raised.empty()) continue;
    const auto raised = run_cli(c.args + c.raised);
    INFO("raised: exit " << raised.exit_code << "\nstderr: " << raised.err);
    CHECK(raised.exit_code == 0);
  }
  // A limit of 0 or a non-number: a short message naming the flag (CLI11's own printed DBL_MAX).
  for (const std::string bad : {"0", "-1", "x"}) {
    const auto run = run_cli("solve" + kOk + " --max-file-size " + bad);
    INFO(bad << ": " << run.err);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains("--max-file-size " + bad + " is not a whole number"));
    CHECK(run.err.size() < 200);
  }
  fs::remove_all(d);
}

TEST_CASE("roughsphere --version prints the version and the commit, exit 0") {
  const auto run = run_cli("--version");
  CHECK(run.exit_code == 0);
  // The project's version (CMakeLists.txt project(... VERSION 0.2.0)) and a commit field.
  CHECK_THAT(run.out, Catch::StartsWith("roughsphere 0.2.0 (commit "));
}
