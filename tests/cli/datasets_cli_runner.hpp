#pragma once
// Runs the `roughsphere` executable (roughsphere::test::cli_path()) through the shell and captures its
// exit code, standard output and standard error. For the `datasets` command's tests.
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "../datasets/temp_dir.hpp"
#include "../test_paths.hpp"

namespace roughsphere::test {

struct CliResult {
  int exit_code = -1;      ///< the program's exit status; -1 when it died from a signal
  std::string out, err;
};

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// `args` is appended to the executable's path as-is (quote paths with shell_quote).
inline CliResult run_roughsphere(const std::string& args, const std::string& environment = "") {
  static TempDir capture;
  const auto out = capture / "stdout.txt";
  const auto err = capture / "stderr.txt";
  const std::string command = environment + " " + shell_quote(roughsphere::test::cli_path()) + " " + args + " >" +
                              shell_quote(out.string()) + " 2>" + shell_quote(err.string());
  const int status = std::system(command.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_bytes(out);
  r.err = read_bytes(err);
  return r;
}

}  // namespace roughsphere::test
