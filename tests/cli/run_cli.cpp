#include "run_cli.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include "../test_paths.hpp"

namespace roughsphere::test {
namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

CliRun run_cli(const std::string& arguments) {
  return run_shell(std::string("'") + roughsphere::test::cli_path() + "' " + arguments);
}

CliRun run_shell(const std::string& command_line) {
  char dir_template[] = "/tmp/roughsphere-cli-XXXXXX";
  const std::string dir = mkdtemp(dir_template);
  const std::string out = dir + "/out", err = dir + "/err";
  const std::string command = command_line + " >" + out + " 2>" + err + " </dev/null";
  const int status = std::system(command.c_str());
  CliRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.out = slurp(out);
  run.err = slurp(err);
  std::remove(out.c_str());
  std::remove(err.c_str());
  rmdir(dir.c_str());
  return run;
}

}  // namespace roughsphere::test
