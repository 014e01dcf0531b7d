#include "test_paths.hpp"

namespace roughsphere::test {

const std::string& source_dir() {
  static const std::string dir = ROUGHSPHERE_SOURCE_DIR;
  return dir;
}

const std::string& cli_path() {
  static const std::string path = ROUGHSPHERE_CLI;
  return path;
}

}  // namespace roughsphere::test
