#pragma once
// Where the tests find the source tree (shipped data, examples) and the `roughsphere` executable.
// Both are fixed at configure time in test_paths.cpp alone, so no other test object depends on
// where the tree was cloned (a compiler cache can reuse them across clones).
#include <string>

namespace roughsphere::test {

/// The project's source directory (absolute, no trailing slash).
const std::string& source_dir();
/// The `roughsphere` executable of this build (absolute).
const std::string& cli_path();

}  // namespace roughsphere::test
