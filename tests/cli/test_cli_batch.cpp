// `roughsphere solve --batch`: a table of contacts, one result row per input row (issue 16).
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "run_cli.hpp"
#include "test_files.hpp"
#include "../test_paths.hpp"

using roughsphere::test::fresh_dir;
using roughsphere::test::read_bytes;
using roughsphere::test::run_cli;
using roughsphere::test::run_shell;

namespace {

namespace fs = std::filesystem;

fs::path write_table(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path p = dir / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

/// The CSV output's rows as cells, header first.
std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) cells.push_back(std::move(cell)), cell.clear();
      else cell += c;
    }
    cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t k = 0; k < header.size(); ++k)
    if (header[k] == name) return k;
  FAIL("no column " << name);
  return 0;
}

/// `solve --json` for one contact: the single-contact path the batch must agree with.
nlohmann::json solve_json(const std::string& flags) {
  const auto run = run_cli("solve " + flags + " --json");
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  return nlohmann::json::parse(run.out);
}

}  // namespace

TEST_CASE("solve --batch: the header's units apply to the cells; bare SI and units in cells agree") {
  const fs::path dir = fresh_dir("batch-units");
  const auto reference = solve_json("--model compact --rho 25mm --Eprime 112GPa --sigma 1um --F 50N");
  for (const std::string& table :
       {std::string("rho [mm], Eprime [GPa], sigma [um], F [N]\n25,112,1,50\n"),
        std::string("rho [m],Eprime [Pa],sigma [nm],F [kN]\n0.025,112e9,1000,0.05\n"),
        std::string("rho,Eprime,sigma,F\n25mm,112GPa,1um,50N\n")}) {
    INFO(table);
    const auto run = run_cli("solve --batch " + write_table(dir, "t.csv", table).string());
    INFO(run.err);
    REQUIRE(run.exit_code == 0);
    const auto rows = csv_rows(run.out);
    REQUIRE(rows.size() == 2);
    const auto& h = rows[0];
    CHECK(rows[1][column(h, "line")] == "2");
    CHECK(rows[1][column(h, "status")] == "converged");
    // The inputs as `solve --json` echoes them (its "inputs" object), then the outputs.
    for (const auto& [key, input] : {std::pair<const char*, const char*>{"rho_m", "rho_m"}, {"sigma_m", "sigma_m"},
                                     {"load_N", "F_N"}, {"slope", "m"}})
      CHECK(std::stod(rows[1][column(h, key)]) == Approx(reference["inputs"][input].get<double>()).epsilon(1e-12));
    for (const char* key : {"a_H_m", "P0_Pa", "a_L_m", "kappa_m"})
      CHECK(std::stod(rows[1][column(h, key)]) == Approx(reference[key].get<double>()).epsilon(1e-12));
  }
  // A unit that is not a length names the column.
  const auto bad = run_cli("solve --batch " + write_table(dir, "u.csv", "rho [GPa], Eprime, sigma, F\n1,2,3,4\n").string());
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find(":1: column 'rho [GPa]'") != std::string::npos);
}

TEST_CASE("solve --batch: a flag on the command line applies to every row") {
  const fs::path dir = fresh_dir("batch-flags");
  const fs::path t = write_table(dir, "t.csv", "sigma [um], F [N]\n1,50\n0.5,10\n2,200\n");
  const auto run = run_cli("solve --batch " + t.string() + " --rho 25mm --Eprime 112GPa --model full --c1 6.27GPa --c2 -0.23");
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const auto rows = csv_rows(run.out);
  REQUIRE(rows.size() == 4);
  const auto& h = rows[0];
  const double sigma_um[] = {1, 0.5, 2}, load_N[] = {50, 10, 200};
  for (int i = 0; i < 3; ++i) {
    const auto& r = rows[i + 1];
    CHECK(r[column(h, "model")] == "full");
    CHECK(std::stod(r[column(h, "rho_m")]) == 0.025);
    CHECK(std::stod(r[column(h, "Eprime_Pa")]) == 112e9);
    // Each row equals the single solve with the same flags (the batch adds nothing of its own).
    const auto one = solve_json("--model full --rho 25mm --Eprime 112GPa --c1 6.27GPa --c2 -0.23 --sigma " +
                                std::to_string(sigma_um[i]) + "um --F " + std::to_string(load_N[i]) + "N");
    CHECK(std::stod(r[column(h, "a_L_m")]) == Approx(one["a_L_m"].get<double>()).epsilon(1e-12));
  }
  // The same input in a column and on the command line is refused: which one would apply?
  const auto both = run_cli("solve --batch " + t.string() + " --rho 25mm --Eprime 112GPa --F 3N");
  CHECK(both.exit_code == 2);
  CHECK(both.err.find("column 'F' is also given on the command line") != std::string::npos);
}

TEST_CASE("solve --batch: a bad row is named by its line and does not stop the others") {
  const fs::path dir = fresh_dir("batch-bad");
  // Line 3 is not a number, line 4 is blank (skipped, still counted), line 5 is out of range.
  const fs::path t = write_table(dir, "t.csv",
                                 "rho [mm], Eprime [GPa], sigma [um], F [N]\n25,112,1,50\n25,112,abc,50\n\n"
                                 "25,112,2000,50\n10,200,0.5,10\n");
  const auto run = run_cli("solve --batch " + t.string());
  CHECK(run.exit_code == 2);  // documented: some row was bad
  CHECK(run.err.find("t.csv:3: column 'sigma [um]': 'abc' is not a number") != std::string::npos);
  CHECK(run.err.find("t.csv:5: column sigma:") != std::string::npos);
  CHECK(run.err.find("is outside") != std::string::npos);  // the range table's wording
  const auto rows = csv_rows(run.out);
  REQUIRE(rows.size() == 5);
  const auto& h = rows[0];
  const std::pair<const char*, const char*> expected[] = {
      {"2", "converged"}, {"3", "bad_input"}, {"5", "bad_input"}, {"6", "converged"}};
  for (int i = 0; i < 4; ++i) {
    CHECK(rows[i + 1][column(h, "line")] == expected[i].first);
    CHECK(rows[i + 1][column(h, "status")] == expected[i].second);
  }
  CHECK(rows[2][column(h, "a_L_m")].empty());  // no number for a bad row
}

TEST_CASE("solve --batch --strict stops at the first bad row and writes no --out file") {
  const fs::path dir = fresh_dir("batch-strict");
  const fs::path t = write_table(dir, "t.csv", "rho [mm], Eprime [GPa], sigma [um], F [N]\n25,112,1,50\n25,112,1,-5\n25,112,1,60\n");
  const auto to_file = run_cli("solve --batch " + t.string() + " --strict --out " + (dir / "o.csv").string());
  CHECK(to_file.exit_code == 2);
  CHECK(to_file.err.find("t.csv:3:") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "o.csv"));
  const auto to_stdout = run_cli("solve --batch " + t.string() + " --strict");
  CHECK(to_stdout.exit_code == 2);
  const auto rows = csv_rows(to_stdout.out);
  REQUIRE(rows.size() == 2);  // the header and line 2: nothing after the bad row
  CHECK(rows[1][0] == "2");
  // Without --strict the same table gives every row and the file.
  const auto lenient = run_cli("solve --batch " + t.string() + " --out " + (dir / "o.csv").string());
  CHECK(lenient.exit_code == 2);
  CHECK(csv_rows(read_bytes(dir / "o.csv")).size() == 4);
}

TEST_CASE("solve --batch --out F.jsonl writes one JSON object per row; an existing file needs --force") {
  const fs::path dir = fresh_dir("batch-jsonl");
  const fs::path t = write_table(dir, "t.csv", "model, rho [mm], Eprime [GPa], sigma [um], F [N]\ncompact,25,112,1,50\nhertz,25,112,1,50\n");
  const fs::path out = dir / "o.jsonl";
  const auto run = run_cli("solve --batch " + t.string() + " --out " + out.string());
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  CHECK(run.out.empty());
  std::istringstream lines(read_bytes(out));
  std::vector<nlohmann::json> objects;
  for (std::string line; std::getline(lines, line);) objects.push_back(nlohmann::json::parse(line));
  REQUIRE(objects.size() == 2);
  CHECK(objects[0]["model"] == "compact");
  CHECK(objects[1]["model"] == "hertz");
  CHECK(objects[1]["P0_ratio"].get<double>() == 1.0);  // Hertz: P0 = P0_H by definition
  const auto reference = solve_json("--model compact --rho 25mm --Eprime 112GPa --sigma 1um --F 50N");
  for (const char* key : {"status", "a_L_m", "kappa_m", "gamma"}) CHECK(objects[0][key] == reference[key]);
  const auto again = run_cli("solve --batch " + t.string() + " --out " + out.string());
  CHECK(again.exit_code == 2);
  CHECK(again.err.find("--force") != std::string::npos);
  CHECK(run_cli("solve --batch " + t.string() + " --out " + out.string() + " --force").exit_code == 0);
}

TEST_CASE("solve --batch - reads the table from standard input") {
  const fs::path dir = fresh_dir("batch-stdin");
  const fs::path t = write_table(dir, "t.csv", "rho [mm], Eprime [GPa], sigma [um], F [N]\n25,112,1,50\n25,112,x,50\n");
  const auto from_file = run_cli("solve --batch " + t.string());
  const auto piped = run_shell("sh -c \"cat '" + t.string() + "' | '" + roughsphere::test::cli_path() + "' solve --batch -\"");  // run_shell's own stdin is /dev/null
  CHECK(piped.exit_code == from_file.exit_code);
  CHECK(piped.out == from_file.out);
  CHECK(piped.err.find("standard input:3:") != std::string::npos);
}

TEST_CASE("solve --batch: rows come out in input order whatever the thread count") {
  const fs::path dir = fresh_dir("batch-order");
  // 3000 rows (12 blocks of 256 rows shared by the threads), loads rising with the line, a full
  // solve every 100th row (slower: blocks finish out of order), a bad row every 997th.
  std::string table = "model, rho [mm], Eprime [GPa], sigma [um], F [N], c1 [GPa], c2\n";
  for (int i = 0; i < 3000; ++i) {
    const bool full = i % 100 == 0;
    table += std::string(full ? "full" : "compact") + ",25,112,1," +
             (i % 997 == 5 ? std::string("bad") : std::to_string(1 + i)) + (full ? ",6.27,-0.23\n" : ",,\n");
  }
  const fs::path t = write_table(dir, "t.csv", table);
  const auto one = run_cli("solve --batch " + t.string() + " --threads 1");
  const auto two = run_cli("solve --batch " + t.string() + " --threads 2");
  CHECK(one.exit_code == 2);
  CHECK(two.exit_code == 2);
  CHECK(one.out == two.out);
  CHECK(one.err == two.err);
  const auto rows = csv_rows(two.out);
  REQUIRE(rows.size() == 3001);
  const auto& h = rows[0];
  for (std::size_t i = 1; i < rows.size(); ++i) {
    REQUIRE(rows[i][column(h, "line")] == std::to_string(i + 1));
    if (rows[i][column(h, "status")] == "converged")
      CHECK(std::stod(rows[i][column(h, "load_N")]) == static_cast<double>(i));
  }
}
