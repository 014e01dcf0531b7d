// The shipped data files are what their generators make: rerunning `datasets generate` and
// `sweep` with the defaults reproduces datasets/data/*.h5 byte for byte. A change to the models
// that moves a number must come with regenerated files (and a reviewed gates file).
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "run_cli.hpp"
#include "../test_paths.hpp"

using roughsphere::test::run_cli;
namespace fs = std::filesystem;

namespace {
std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
const fs::path kData = fs::path(roughsphere::test::source_dir()) / "datasets" / "data";
}  // namespace

TEST_CASE("the shipped synthetic sets and the sweep regenerate byte for byte") {
  std::string pattern = (fs::temp_directory_path() / "roughsphere-regen-XXXXXX").string();
  REQUIRE(mkdtemp(pattern.data()));
  const fs::path dir = pattern;
  const auto generated = run_cli("datasets generate --out " + dir.string());
  INFO(generated.err);
  REQUIRE(generated.exit_code == 0);
  for (const char* name : {"synthetic-full.h5", "synthetic-greenwood-tripp.h5", "synthetic-full-drawn-inputs.h5"}) {
    INFO(name << ": regenerate with `roughsphere datasets generate --out datasets/data --force`");
    CHECK(bytes(dir / name) == bytes(kData / name));
  }
  const auto swept = run_cli("sweep --threads 2 --out " + (dir / "sweep.h5").string());
  INFO(swept.err);
  REQUIRE(swept.exit_code == 0);
  INFO("regenerate with `roughsphere sweep --out datasets/data/full-model-sweep.h5 --force`");
  CHECK(bytes(dir / "sweep.h5") == bytes(kData / "full-model-sweep.h5"));
  fs::remove_all(dir);
}
