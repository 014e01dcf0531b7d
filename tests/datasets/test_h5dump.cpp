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

namespace {
// A Python interpreter with h5py (Debian package python3-h5py), or "" when there is none.
std::string python_with_h5py() {
  for (const char* python : {"python3", "/usr/bin/python3"})
    if (std::system((std::string(python) + " -c 'import h5py' >/dev/null 2>&1").c_str()) == 0)
      return python;
  return "";
}
}  // namespace

TEST_CASE("h5py reads a data-set file, and the store reads a file h5py wrote", "[datasets][h5py]") {
  const std::string python = python_with_h5py();
  if (python.empty()) {
    WARN("h5py not found (install python3-h5py); skipping the h5py interoperability check");
    return;
  }
  test::TempDir dir;
  const auto ours = dir / "ours.h5";
  const datasets::DataSet set = test::example_set("for-h5py");
  datasets::write_data_file(ours, {set}, datasets::Overwrite::refuse);
  const auto theirs = dir / "theirs.h5";
  const auto script = dir / "check.py";
  test::write_text(script, R"(import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r") as f:
    assert f.attrs["schema"] == "roughsphere-datasets", f.attrs["schema"]
    g = f["for-h5py"]
    assert g.attrs["synthetic"] is np.True_ or g.attrs["synthetic"] == True
    assert isinstance(g.attrs["title"], str)
    assert g["load"].attrs["units"] == "N"
    print(repr(float(g.attrs["sigma_m"])), " ".join(repr(float(x)) for x in g["load"][...]))
with h5py.File(sys.argv[2], "w") as f:
    f.attrs["schema"] = "roughsphere-datasets"
    f.attrs["schema_version"] = 1
    g = f.create_group("from-h5py")
    for k, v in dict(title="written by h5py", source="test", materials="steel / steel").items():
        g.attrs[k] = v
    g.attrs["synthetic"] = True
    for k, v in dict(E1_Pa=207e9, nu1=0.3, E2_Pa=207e9, nu2=0.3, rho_m=0.0127, sigma_m=1e-6, m=0.076).items():
        g.attrs[k] = v
    g.create_dataset("load", data=np.array([1.0, 10.0])).attrs["units"] = "N"
    g.create_dataset("compliance", data=np.array([1.5, 4.0])).attrs["units"] = "um"
)");
  const std::string out = run(python + " '" + script.string() + "' '" + ours.string() + "' '" + theirs.string() + "'");
  // Python's repr is the shortest round-trip form, like std::to_chars: the same text for the same double.
  CHECK_THAT(out, Contains("1.2e-06 1.0 10.0 33.333333333333336"));
  const datasets::DataFile f = datasets::read_data_file(theirs);
  REQUIRE(f.sets.size() == 1);
  CHECK(f.sets[0].synthetic);
  CHECK(f.sets[0].title == "written by h5py");
  CHECK(f.sets[0].compliance_m == std::vector<double>{1.5 / 1e6, 4.0 / 1e6});
}
