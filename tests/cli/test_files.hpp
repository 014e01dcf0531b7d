#pragma once
// Small file helpers shared by the CLI tests: a fresh temporary folder, a file's exact bytes.
#include <stdlib.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace roughsphere::test {

/// A new, empty folder under the system's temporary folder, named after `tag`.
inline std::filesystem::path fresh_dir(const std::string& tag) {
  std::string pattern = (std::filesystem::temp_directory_path() / ("roughsphere-" + tag + "-XXXXXX")).string();
  REQUIRE(mkdtemp(pattern.data()));
  return pattern;
}

/// The file's bytes (empty when it cannot be read).
inline std::string read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace roughsphere::test
