// The set and point counts the READMEs state agree with the shipped files (issue 12: they had
// drifted to 92 and 71 points where the files hold 87 and 72). Both numbers are read here, the
// claim from the README text and the truth from the HDF5 files, so neither can drift alone.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>

#include "roughsphere/datasets/store.hpp"
#include "../test_paths.hpp"

namespace fs = std::filesystem;
using namespace roughsphere;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  REQUIRE(in);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

struct Counts {
  std::size_t sets = 0, points = 0;
};

Counts counts_of(const fs::path& file) {
  Counts c;
  for (const auto& s : datasets::read_data_file(file).sets) {
    ++c.sets;
    c.points += s.size();
  }
  return c;
}

// "(11 sets, 72 points)" after the file's name in datasets/data/README.md.
Counts claimed_for(const std::string& text, const std::string& file) {
  const std::regex re("`" + file + "` \\((\\d+) sets, (\\d+) points\\)");
  std::smatch m;
  REQUIRE(std::regex_search(text, m, re));
  return {std::stoul(m[1]), std::stoul(m[2])};
}

}  // namespace

TEST_CASE("datasets/data/README.md states each shipped file's set and point counts",
          "[datasets][shipped][docs]") {
  const fs::path data = fs::path(test::source_dir()) / "datasets" / "data";
  const std::string readme = read_text(data / "README.md");
  for (const char* file : {"synthetic-full.h5", "synthetic-greenwood-tripp.h5", "synthetic-full-drawn-inputs.h5"}) {
    INFO(file);
    const Counts claim = claimed_for(readme, file);
    const Counts truth = counts_of(data / file);
    CHECK(claim.sets == truth.sets);
    CHECK(claim.points == truth.points);
  }
}

TEST_CASE("datasets/README.md states the families' total set and point counts",
          "[datasets][shipped][docs]") {
  const fs::path root = fs::path(test::source_dir()) / "datasets";
  const std::string readme = read_text(root / "README.md");
  // "Families (...): 13 sets, 6 to 8 loads each (87 points)"
  const std::regex re("Families \\([^)]*\\): (\\d+) sets, (\\d+) to (\\d+) loads each \\((\\d+) points\\)");
  std::smatch m;
  REQUIRE(std::regex_search(readme, m, re));
  Counts truth;
  std::size_t fewest = SIZE_MAX, most = 0;
  for (const auto& e : fs::directory_iterator(root / "data")) {
    if (e.path().extension() != ".h5" || e.path().filename().string().rfind("synthetic-", 0) != 0)
      continue;
    for (const auto& s : datasets::read_data_file(e.path()).sets) {
      ++truth.sets;
      truth.points += s.size();
      fewest = std::min(fewest, s.size());
      most = std::max(most, s.size());
    }
  }
  CHECK(std::stoul(m[1]) == truth.sets);
  CHECK(std::stoul(m[2]) == fewest);
  CHECK(std::stoul(m[3]) == most);
  CHECK(std::stoul(m[4]) == truth.points);
}
