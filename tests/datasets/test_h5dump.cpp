// Files written by the store are readable without this code: the HDF5 command-line tool h5dump
// shows the schema, the h5py-compatible boolean and every number exactly. Skipped (with a
// warning) when h5dump is not installed (Debian package hdf5-tools).
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "example_sets.hpp"
#include "roughsphere/datasets/store.hpp"
#include "temp_dir.hpp"

using namespace roughsphere;
using Catch::Matchers::Contains;

namespace {

bool have_h5dump() { return std::system("command -v h5dump >/dev/null 2>&1") == 0; }

std::string run(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  const int status = ::pclose(pipe);
  INFO(command << "\n" << out);
  REQUIRE(status == 0);
  return out;
}

// The numbers between "DATA {" and the closing brace of an `h5dump -y -m %.17g -d` listing.
std::vector<double> dumped_numbers(const std::string& dump) {
  const auto begin = dump.find("DATA {");
  REQUIRE(begin != std::string::npos);
  const auto end = dump.find('}', begin);
  std::string body = dump.substr(begin + 6, end - begin - 6);
  for (char& c : body)
    if (c == ',') c = ' ';
  std::istringstream in(body);
  std::vector<double> values;
  std::string token;
  while (in >> token) values.push_back(std::strtod(token.c_str(), nullptr));
  return values;
}

}  // namespace

TEST_CASE("h5dump reads a data-set file: schema, boolean, units and exact numbers",
          "[datasets][h5dump]") {
  if (!have_h5dump()) {
    WARN("h5dump not found (install hdf5-tools); skipping the command-line readability check");
    return;
  }
  test::TempDir dir;
  const auto path = dir / "dump.h5";
  const datasets::DataSet set = test::example_set("dump-me");
  datasets::write_data_file(path, {set}, datasets::Overwrite::refuse);
  const std::string file = "'" + path.string() + "'";

  const std::string all = run("h5dump -A " + file);
  CHECK_THAT(all, Contains("\"roughsphere-datasets\"") && Contains("GROUP \"dump-me\"") &&
                      Contains("ATTRIBUTE \"sigma_m\"") && Contains("ATTRIBUTE \"source\""));

  const std::string synthetic = run("h5dump -a /dump-me/synthetic " + file);
  CHECK_THAT(synthetic, Contains("\"TRUE\"") && Contains("(0): TRUE"));

  // %.17g prints every double so that it reads back to the same value.
  const std::string load = run("h5dump -y -w 0 -m %.17g -d /dump-me/load " + file);
  CHECK(dumped_numbers(load) == set.load_N);
  CHECK_THAT(load, Contains("\"N\""));
  const std::string radius = run("h5dump -y -w 0 -m %.17g -d /dump-me/contact_radius " + file);
  CHECK(dumped_numbers(radius) == set.contact_radius_m);
  CHECK_THAT(radius, Contains("ATTRIBUTE \"units\"") && Contains("\"m\""));
}
