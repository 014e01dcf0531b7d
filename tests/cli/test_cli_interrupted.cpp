// Nothing lost: `datasets import --append`, `fit --out --force` and `report --out --force` are
// killed (SIGKILL, which no handler can intercept) on entry to chosen file-changing system calls:
// the first, a quarter, half and three quarters of the way, around each rename or link that puts
// a result in place, and the last (file_call_killer.hpp). After every kill the user's earlier file
// (or report folder) must be there, complete: either exactly the earlier bytes, or (when the kill
// came after the command had put its result in place) a complete new result. Never a missing,
// empty or half-written file, and nothing left under a name a user would take for a result.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "file_call_killer.hpp"
#include "run_cli.hpp"
#include "test_files.hpp"
#include "../test_paths.hpp"

using roughsphere::test::fresh_dir;
using roughsphere::test::read_bytes;
using roughsphere::test::run_cli;
namespace fs = std::filesystem;

namespace {
const fs::path kSource = roughsphere::test::source_dir();



/// Where to kill a run that made `calls` file-changing system calls: at every one of them when
/// there are at most 40; otherwise the first, a quarter, half and three quarters of the way, each
/// call that puts a file in place with the calls on either side of it (the moment an interrupted
/// rename would do harm), and 8 calls spread over the last quarter (where results are written).
std::set<int> kill_points(const std::vector<long>& calls) {
  const int n = static_cast<int>(calls.size());
  std::set<int> points;
  if (n <= 40) {
    for (int i = 1; i <= n; ++i) points.insert(i);
    return points;
  }
  points = {1, n / 4, n / 2, 3 * n / 4, n};
  for (int i = 0; i < n; ++i)
    if (roughsphere::test::is_commit_call(calls[i]))
      for (int at : {i, i + 1, i + 2}) points.insert(at);  // 1-based: before, at, after the commit
  for (int k = 1; k <= 8; ++k) points.insert(3 * n / 4 + k * (n - 3 * n / 4) / 9);
  std::set<int> valid;
  for (int p : points)
    if (p >= 1 && p <= n) valid.insert(p);
  return valid;
}

/// Runs the command once to its end to learn its file-changing calls, then again from the
/// earlier state (`reset`) killed at each of kill_points(); after every run `check` must hold.
/// Returns how many runs were killed, and how many of those at or next to a commit call.
struct Kills {
  int calls = 0, killed = 0;
};
Kills kill_while_writing(const std::vector<std::string>& args, const std::function<void()>& reset,
                         const std::function<void()>& check) {
  reset();
  const roughsphere::test::TracedRun whole = roughsphere::test::run_killed_at_file_call(roughsphere::test::cli_path(), args, 0);
  REQUIRE(whole.finished);
  check();
  Kills kills;
  kills.calls = static_cast<int>(whole.file_calls.size());
  for (int at : kill_points(whole.file_calls)) {
    reset();
    const roughsphere::test::TracedRun run = roughsphere::test::run_killed_at_file_call(roughsphere::test::cli_path(), args, at);
    INFO("killed on entry to file-changing call " << at << " of " << kills.calls);
    CHECK_FALSE(run.finished);
    check();
    ++kills.killed;
  }
  return kills;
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
/// under a name a user would take for a result; and the empty, hidden lock file ".name.lock" of
/// the writer's lock (write_lock.hpp), which stays by design.
void check_only_temporaries(const fs::path& dir, const std::vector<std::string>& keep) {
  for (const auto& name : leftovers(dir, keep)) {
    INFO(name);
    const bool lock = name.front() == '.' && name.size() > 5 && name.compare(name.size() - 5, 5, ".lock") == 0;
    CHECK((name.find(".tmp") != std::string::npos || lock));
    if (lock) CHECK(fs::file_size(dir / name) == 0);
  }
}
}  // namespace

/// Removes what killed runs left in `dir` (names with ".tmp"). The next run would sweep them
/// itself (their PID is gone), but with extra file-changing calls: removed here, every run makes
/// the same calls as the first, so that a kill point means the same moment in each run.
void remove_leftovers(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp") != std::string::npos) fs::remove_all(e.path());
}

void write_bytes(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
}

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
  int saw_earlier = 0, saw_new = 0;
  const Kills kills = kill_while_writing(args, [&] { remove_leftovers(dir); write_bytes(store, earlier); }, [&] {
    REQUIRE(fs::is_regular_file(store));
    if (read_bytes(store) == earlier) {
      ++saw_earlier;
      return;
    }
    // Otherwise the append was complete: the file reads, and holds both sets.
    const auto list = run_cli("datasets list " + store.string());
    INFO(list.err);
    CHECK(list.exit_code == 0);
    CHECK_THAT(list.out, Catch::Contains("(2 sets)"));
    ++saw_new;
  });
  CHECK(saw_earlier >= 2);  // killed before the commit: the earlier file, byte for byte
  CHECK(saw_new >= 2);      // the whole run, and a kill after the commit: the complete new file
  check_only_temporaries(dir, {"store.h5"});
  std::printf("datasets import --append: %d file-changing calls, killed at %d of them; %d times the earlier "
              "file, %d times the complete new one\n", kills.calls, kills.killed, saw_earlier, saw_new);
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
  int saw_earlier = 0, saw_new = 0;
  const Kills kills = kill_while_writing(args, [&] { remove_leftovers(dir); write_bytes(out, earlier); }, [&] {
    REQUIRE(fs::is_regular_file(out));
    const std::string now = read_bytes(out);
    if (now == earlier) {
      ++saw_earlier;
      return;
    }
    const auto json = nlohmann::json::parse(now);  // complete: parses, and is the new fit
    CHECK(json["provenance"]["correlation"] == "all");
    ++saw_new;
  });
  CHECK(saw_earlier >= 2);
  CHECK(saw_new >= 2);
  check_only_temporaries(dir, {"coefficients.json"});
  std::printf("fit --out --force: %d file-changing calls, killed at %d of them; %d times the earlier file, "
              "%d times the complete new one\n", kills.calls, kills.killed, saw_earlier, saw_new);
  fs::remove_all(dir);
}

TEST_CASE("killing report --force leaves the earlier report complete") {
  const fs::path dir = fresh_dir("kill-report");
  const fs::path saved = fresh_dir("kill-report-earlier");
  const fs::path out = dir / "report";
  const std::vector<std::string> files{"index.html", "summary.json", "summary.md", "gates.junit.xml",
                                       "envelope.csv", "predictions.csv", "validation.csv"};
  REQUIRE(run_cli("report --no-speed --out " + (saved / "report").string()).exit_code == 0);
  // Mark the earlier report so that it can be told from a new one.
  std::ofstream(saved / "report" / "summary.md", std::ios::app) << "\nearlier report\n";
  const std::string earlier_md = read_bytes(saved / "report" / "summary.md");
  const auto reset = [&] {
    remove_leftovers(out.parent_path());
    fs::remove_all(out);
    fs::copy(saved / "report", out);
  };
  int saw_earlier = 0, saw_new = 0;
  const Kills kills = kill_while_writing({"report", "--no-speed", "--out", out.string(), "--force"}, reset, [&] {
    REQUIRE(fs::is_directory(out));
    for (const auto& f : files) {
      INFO(f);
      REQUIRE(fs::is_regular_file(out / f));
    }
    const nlohmann::json summary = nlohmann::json::parse(read_bytes(out / "summary.json"));
    CHECK(summary.contains("all_gates_passed"));
    CHECK(leftovers(out, files).empty());  // one report, not a mix of two
    ++(read_bytes(out / "summary.md") == earlier_md ? saw_earlier : saw_new);
  });
  CHECK(saw_earlier >= 2);
  CHECK(saw_new >= 2);
  check_only_temporaries(dir, {"report"});
  std::printf("report --force: %d file-changing calls, killed at %d of them; %d times the earlier report, "
              "%d times the complete new one\n", kills.calls, kills.killed, saw_earlier, saw_new);
  fs::remove_all(dir);
  fs::remove_all(saved);
}
