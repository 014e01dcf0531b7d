// Every shipped file under datasets/data passes schema validation (a data-set file or a sweep
// table), every synthetic set names its generator and seed, and h5dump reads a shipped file.
// Until the lead generates the shipped files (after the full model is merged) there are none, and
// the test says so with a warning instead of passing silently.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>

#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/store.hpp"
#include "roughsphere/datasets/sweep_table.hpp"
#include "../test_paths.hpp"

using namespace roughsphere;
using Catch::Matchers::Contains;

TEST_CASE("every shipped data file passes schema validation", "[datasets][shipped]") {
  const std::filesystem::path dir = std::filesystem::path(roughsphere::test::source_dir()) / "datasets" / "data";
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_directory(dir))
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".h5") files.push_back(e.path());
  if (files.empty()) {
    WARN("no shipped .h5 files in " << dir << " yet; nothing to validate");
    return;
  }
  for (const auto& f : files) {
    INFO(f);
    try {
      const datasets::DataFile d = datasets::read_data_file(f);
      CHECK_FALSE(d.sets.empty());
      for (const auto& s : d.sets) {
        INFO(s.name);
        CHECK(datasets::validation_errors(s).empty());
        if (s.synthetic) CHECK_THAT(s.source, Contains("seed"));
        // A shipped set generated from the compact model would compare the model with itself.
        CHECK_THAT(s.source, !Contains("truth model: compact"));
      }
    } catch (const datasets::DataError& e) {
      // Not a data-set file: then it must be a valid sweep table.
      INFO(e.what());
      REQUIRE_THAT(e.what(), Contains("is 'roughsphere-sweep'"));
      const datasets::SweepTable t = datasets::read_sweep_table(f);
      CHECK(t.rows() > 0);
    }
  }
  if (std::system("command -v h5dump >/dev/null 2>&1") == 0) {
    const std::string command = "h5dump -A '" + files.front().string() + "' >/dev/null";
    CHECK(std::system(command.c_str()) == 0);
  } else {
    WARN("h5dump not found (install hdf5-tools); skipping the command-line read of a shipped file");
  }
}
