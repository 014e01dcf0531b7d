#pragma once
// Runs the built `roughsphere` executable with arguments through the shell and captures what it
// printed and its exit code: the CLI is tested as a user (or a CI script) runs it.
#include <string>

namespace roughsphere::test {

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// `arguments` is appended to the executable's path as shell words (quote them yourself).
CliRun run_cli(const std::string& arguments);

/// Runs a whole shell command line (stdin from /dev/null) and captures its output and exit code.
CliRun run_shell(const std::string& command_line);

}  // namespace roughsphere::test
