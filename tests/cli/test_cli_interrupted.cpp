// Nothing lost: `datasets import --append`, `fit --out --force` and `report --out --force` are
// killed (SIGKILL, which no handler can intercept) at a series of moments from their start to their
// end. After every kill the user's earlier file (or report folder) must be there, complete: either
// exactly the earlier bytes, or (when the kill came after the command had put its result in place)
// a complete new result. Never a missing, empty or half-written file.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "run_cli.hpp"
#include "test_files.hpp"

using roughsphere::test::fresh_dir;
using roughsphere::test::read_bytes;
using roughsphere::test::run_cli;
namespace fs = std::filesystem;

namespace {
const fs::path kSource = ROUGHSPHERE_SOURCE_DIR;



/// Starts the CLI with `args` (no shell in between, so the signal reaches it), waits `delay`,
/// kills it. Returns true when it had already finished by itself (then it was not killed).
bool run_and_kill(const std::vector<std::string>& args, std::chrono::milliseconds delay) {
  std::fflush(nullptr);  // or the child would inherit, and flush, this process's buffered output
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, STDOUT_FILENO);
    ::dup2(devnull, STDERR_FILENO);
    std::vector<char*> argv{const_cast<char*>(ROUGHSPHERE_CLI)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(ROUGHSPHERE_CLI, argv.data());
    std::_Exit(127);
  }
  std::this_thread::sleep_for(delay);
  int status = 0;
  const bool finished = ::waitpid(pid, &status, WNOHANG) == pid;
  if (!finished) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
  }
  return finished;
}

/// Kills the command at 0, 1, 2, 4, ... ms until a run finishes before its kill; after each run
/// `check` must hold. Returns how many runs were killed part-way.
int kill_at_growing_delays(const std::vector<std::string>& args, const std::function<void()>& check) {
  int killed = 0;
  for (int ms = 0; ms <= 60000; ms = ms == 0 ? 1 : 2 * ms) {
    const bool finished = run_and_kill(args, std::chrono::milliseconds(ms));
    check();
    if (finished) break;
    ++killed;
  }
  return killed;
}

/// Names in `dir` other than `keep`: what killed runs left behind (their temporary files).
std::vector<std::string> leftovers(const fs::path& dir, const std::vector<std::string>& keep) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (std::find(keep.begin(), keep.end(), name) == keep.end()) out.push_back(name);
  }
  return out;
}

/// A killed run may leave its temporary file: hidden (".name.*.tmp") or marked ".tmp-", never
/// under a name a user would take for a result.
void check_only_temporaries(const fs::path& dir, const std::vector<std::string>& keep) {
  for (const auto& name : leftovers(dir, keep)) {
    INFO(name);
    CHECK(name.find(".tmp") != std::string::npos);
  }
}
}  // namespace

TEST_CASE("killing datasets import --append leaves the earlier file intact") {
  const fs::path dir = fresh_dir("kill-import");
  const fs::path store = dir / "store.h5";
  const std::string examples = (kSource / "datasets/examples").string();
  REQUIRE(run_cli("datasets import --csv " + examples + "/example-table.csv --meta " + examples +
                  "/example-table.toml --out " + store.string())
              .exit_code == 0);
  const std::string earlier = read_bytes(store);
  const std::vector<std::string> args{"datasets", "import",   "--csv", examples + "/example-wpd.csv",
                                      "--meta",   examples + "/example-wpd.toml", "--out", store.string(),
                                      "--append"};
  bool appended = false;
  const int killed = kill_at_growing_delays(args, [&] {
    REQUIRE(fs::is_regular_file(store));
    const std::string now = read_bytes(store);
    if (now == earlier) return;
    // Otherwise the append completed: the file reads, and holds both sets.
    const auto list = run_cli("datasets list " + store.string());
    INFO(list.err);
    CHECK(list.exit_code == 0);
    CHECK_THAT(list.out, Catch::Contains("(2 sets)"));
    appended = true;
  });
  CHECK(killed >= 3);  // the command was really interrupted, at several moments
  CHECK(appended);     // and the last run, not killed, did its work
  check_only_temporaries(dir, {"store.h5"});
  std::printf("datasets import --append killed %d times part-way; earlier file intact each time\n", killed);
  fs::remove_all(dir);
}

TEST_CASE("killing fit --out --force leaves the earlier coefficients file intact") {
  const fs::path dir = fresh_dir("kill-fit");
  const fs::path out = dir / "coefficients.json";
  const std::string data = (kSource / "datasets/data/synthetic-full.h5").string();
  REQUIRE(run_cli("fit --correlation eq17 --data " + data + " --out " + out.string()).exit_code == 0);
  const std::string earlier = read_bytes(out);
  const std::vector<std::string> args{"fit", "--correlation", "all", "--data", data, "--out", out.string(),
                                      "--force"};
  const int killed = kill_at_growing_delays(args, [&] {
    REQUIRE(fs::is_regular_file(out));
    const std::string now = read_bytes(out);
    if (now == earlier) return;
    const auto json = nlohmann::json::parse(now);  // complete: parses, and is the new fit
    CHECK(json["provenance"]["correlation"] == "all");
  });
  CHECK(killed >= 3);
  CHECK(read_bytes(out) != earlier);
  check_only_temporaries(dir, {"coefficients.json"});
  std::printf("fit --out --force killed %d times part-way; earlier file intact each time\n", killed);
  fs::remove_all(dir);
}

TEST_CASE("killing report --force leaves the earlier report complete") {
  const fs::path dir = fresh_dir("kill-report");
  const fs::path out = dir / "report";
  const std::vector<std::string> files{"index.html", "summary.json", "summary.md", "gates.junit.xml",
                                       "envelope.csv"};
  REQUIRE(run_cli("report --no-speed --out " + out.string()).exit_code == 0);
  // Mark the earlier report so that it can be told from a new one.
  {
    std::ofstream(out / "summary.md", std::ios::app) << "\nearlier report\n";
  }
  const std::string earlier_md = read_bytes(out / "summary.md");
  bool replaced = false;
  const int killed = kill_at_growing_delays({"report", "--no-speed", "--out", out.string(), "--force"}, [&] {
    REQUIRE(fs::is_directory(out));
    for (const auto& f : files) {
      INFO(f);
      REQUIRE(fs::is_regular_file(out / f));
    }
    const nlohmann::json summary = nlohmann::json::parse(read_bytes(out / "summary.json"));
    CHECK(summary.contains("all_gates_passed"));
    CHECK(leftovers(out, files).empty());  // one report, not a mix of two
    if (read_bytes(out / "summary.md") != earlier_md) replaced = true;
  });
  CHECK(killed >= 3);
  CHECK(replaced);
  check_only_temporaries(dir, {"report"});
  std::printf("report --force killed %d times part-way; a complete report in place each time\n", killed);
  fs::remove_all(dir);
}
