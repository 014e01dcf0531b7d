#include "run_roughsphere.hpp"

#include <CLI/CLI.hpp>
#include <array>
#include <cstdint>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>

#include "datasets_command.hpp"
#include "exit_codes.hpp"
#include "fit_command.hpp"
#include "option_error.hpp"
#include "roughsphere/build_info.hpp"
#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/temporaries.hpp"
#include "roughsphere/model/invalid_input.hpp"
#include "report_command.hpp"
#include "roughsphere/model/input_limits.hpp"
#include "scene_command.hpp"
#include "solve_command.hpp"
#include "sweep_command.hpp"

namespace roughsphere::cli {

namespace {

// CLI11's PositiveNumber prints its range as 300 digits of DBL_MAX: say what is wanted instead.
CLI::Validator whole_number_at_least_one(std::string_view flag) {
  return CLI::Validator(
      [flag = std::string(flag)](std::string& text) -> std::string {
        const bool digits = !text.empty() && text.size() <= 19 &&
                            text.find_first_not_of("0123456789") == std::string::npos;
        if (digits && std::stoull(text) >= 1) return "";
        return flag + " " + text + " is not a whole number in [1, 9999999999999999999]";
      },
      "N>=1");
}

int run_command(int argc, char** argv) {
  CLI::App app{"roughsphere: a smooth elastic sphere on a rough flat (Bahrami, Yovanovich & Culham 2005)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("roughsphere ") + build_info::version() + " (commit " +
                                        build_info::git_commit() + ")");
  // Limits a user can raise; given anywhere on the line (the subcommands fall through to here).
  app.fallthrough();
  // One --max-NAME per row of the limits table (roughsphere/model/input_limits.hpp).
  std::array<std::uint64_t, limits::kind_count> max_values{};
  for (const limits::Limit& l : limits::table()) {
    auto& v = max_values[static_cast<std::size_t>(l.kind)];
    v = l.default_value;
    app.add_option(std::string(l.flag), v,
                   "limit: " + std::string(l.counts) + " (default " + std::to_string(l.default_value) + ")")
        ->check(whole_number_at_least_one(l.flag))
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // the last one given wins
  }
  SolveCommand solve(app);
  DatasetsCommand datasets(app);
  FitCommand fit(app);
  SweepCommand sweep(app);
  ReportCommand report(app);
  SceneCommand scene(app);

  // CLI11 reports an unknown first word only as "a subcommand is required": name it instead.
  auto is_subcommand = [&app](const std::string& word) {
    for (const CLI::App* sub : app.get_subcommands({}))
      if (sub->get_name() == word) return true;
    return false;
  };
  if (argc > 1 && argv[1][0] != '-' && !is_subcommand(argv[1])) {
    std::cerr << "roughsphere: unknown subcommand '" << argv[1] << "'; run 'roughsphere --help'\n";
    return exit_bad_input;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "roughsphere: " << e.what() << '\n';
    return exit_bad_input;
  }

  for (const limits::Limit& l : limits::table())
    limits::set_value(l.kind, max_values[static_cast<std::size_t>(l.kind)]);
  try {
    if (solve.selected()) return solve.run();
    if (datasets.selected()) return datasets.run();
    if (fit.selected()) return fit.run();
    if (sweep.selected()) return sweep.run();
    if (report.selected()) return report.run();
    if (scene.selected()) return scene.run();
  } catch (const OptionError& e) {
    std::cerr << "roughsphere: " << e.what() << '\n';
    return exit_bad_input;
  } catch (const InvalidInput& e) {
    std::cerr << "roughsphere: " << e.what() << '\n';
    return exit_bad_input;
  } catch (const datasets::DataError& e) {  // a user's file: missing, unwritable, locked, full disk
    std::cerr << "roughsphere: " << e.what() << '\n';
    return exit_bad_input;
  } catch (const std::filesystem::filesystem_error& e) {  // a path the user gave (a loop, no permission)
    std::cerr << "roughsphere: " << e.what() << '\n';
    return exit_bad_input;
  } catch (const std::exception& e) {
    std::cerr << "roughsphere: internal error: " << e.what() << '\n';
    return exit_internal_error;
  }
  return exit_bad_input;
}

// Whether everything written to standard output reached it: a full disk, /dev/full or a closed
// pipe must not end in exit 0 with the output cut. Returns the error's text, or "" when fine.
std::string stdout_failure() {
  std::cout.flush();
  const bool stream_failed = !std::cout;
  errno = 0;
  if (std::fflush(stdout) != 0 || std::ferror(stdout) || stream_failed)
    return errno ? std::strerror(errno) : "write error";
  return "";
}

}  // namespace

int run_roughsphere(int argc, char** argv) {
  datasets::install_signal_cleanup();
  int code = run_command(argc, argv);
  if (const std::string failure = stdout_failure(); !failure.empty()) {
    std::cerr << "roughsphere: cannot write to standard output: " << failure << '\n';
    if (code != exit_internal_error) code = exit_bad_input;
  }
  return code;
}

}  // namespace roughsphere::cli
