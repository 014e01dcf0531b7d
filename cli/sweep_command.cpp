#include "sweep_command.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>

#include "exit_codes.hpp"
#include "grid_axis.hpp"
#include "option_error.hpp"
#include "output_options.hpp"
#include "range_option.hpp"
#include "progress.hpp"
#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/sweep_table.hpp"
#include "roughsphere/model/constants.hpp"
#include "roughsphere/model/input_limits.hpp"
#include "roughsphere/model/sweep.hpp"
#include "roughsphere/units/units.hpp"
#include "roughsphere/build_info.hpp"

namespace roughsphere::cli {
namespace {

// One full-model case of the sweep at the default tolerance on one thread: a 16-case grid took
// 0.78 s with --threads 1 (about 0.3 s of it start-up), about 30 ms a case.
constexpr double kSweepSecondsPerCase = 30e-3;

/// The sweep's records as columns (SI or dimensionless), one row per case, in case order.
datasets::SweepTable to_table(const std::vector<SweepRecord>& records, const std::string& grid) {
  datasets::SweepTable t;
  t.generator = "roughsphere sweep";
  t.version = build_info::version();
  t.grid = grid;
  t.notes = "Full numerical model, CMY plastic asperities with Vickers microhardness (Eqs. 3, 5, "
            "6, 7, 10, 11). Frame: rho and E' fixed, F from tau, sigma from alpha, slope from "
            "Lambert-Fletcher. omega_b_edge_ratio = pi E' w_b(a_L) / (4 P0 a_L) (Eq. 19's w_b'(1)). "
            "Rows whose status is not 'converged' hold NaN outputs.";
  struct Col {
    const char* name;
    const char* units;
    std::function<double(const SweepRecord&)> get;
    bool output;
  };
  const double nan = std::nan("");
  const std::vector<Col> cols{
      {"alpha", "1", [](const SweepRecord& r) { return r.inputs.alpha; }, false},
      {"tau", "1", [](const SweepRecord& r) { return r.inputs.tau; }, false},
      {"c2", "1", [](const SweepRecord& r) { return r.inputs.c2; }, false},
      {"c1_over_Eprime", "1", [](const SweepRecord& r) { return r.inputs.c1_over_Eprime; }, false},
      {"rho", "m", [](const SweepRecord& r) { return r.contact.rho_m; }, false},
      {"Eprime", "Pa", [](const SweepRecord& r) { return r.contact.Eprime_Pa; }, false},
      {"sigma", "m", [](const SweepRecord& r) { return r.contact.sigma_m; }, false},
      {"slope", "1", [](const SweepRecord& r) { return r.contact.slope; }, false},
      {"load", "N", [](const SweepRecord& r) { return r.contact.load_N; }, false},
      {"P0_ratio", "1", [](const SweepRecord& r) { return r.result.P0_ratio; }, true},
      {"a_L_ratio", "1", [](const SweepRecord& r) { return r.result.a_L_ratio; }, true},
      {"gamma", "1", [](const SweepRecord& r) { return r.result.gamma; }, true},
      {"kappa_ratio", "1", [](const SweepRecord& r) { return r.result.kappa_ratio; }, true},
      {"omega_b_edge_ratio", "1",
       [](const SweepRecord& r) {
         return pi * r.contact.Eprime_Pa * r.result.omega_b_edge_m / (4.0 * r.result.P0_Pa * r.result.a_L_m);
       },
       true},
      {"u0", "m", [](const SweepRecord& r) { return r.result.u0_m; }, true},
      {"load_residual", "1", [](const SweepRecord& r) { return r.result.diagnostics.load_residual; }, true},
      {"edge_pressure_ratio", "1",
       [](const SweepRecord& r) { return r.result.diagnostics.edge_pressure_ratio; }, true},
      {"iterations", "1", [](const SweepRecord& r) { return double(r.result.diagnostics.iterations); }, true},
      {"nodes", "1", [](const SweepRecord& r) { return double(r.result.diagnostics.nodes); }, true},
  };
  for (const SweepRecord& r : records) t.status.emplace_back(to_string(r.result.report.status));
  for (const Col& c : cols) {
    std::vector<double> values;
    for (const SweepRecord& r : records) {
      const bool usable = r.result.report.usable();
      const double v = c.get(r);
      values.push_back(c.output && !usable ? nan : v);
    }
    t.add_column(c.name, c.units, std::move(values));
  }
  return t;
}

}  // namespace

SweepCommand::SweepCommand(CLI::App& app) {
  command_ = app.add_subcommand("sweep", "run the full model over a grid of alpha, tau, c2, c1/E' into HDF5");
  add_lock_timeout_option(*command_);
  command_->add_option("--alpha", alpha_, "alpha axis: log:LO:HI:N, lin:LO:HI:N or a,b,c")->capture_default_str();
  command_->add_option("--tau", tau_, "tau = rho/a_H axis")->capture_default_str();
  command_->add_option("--c2", c2_, "microhardness exponent axis, each in (-1, 0]")->capture_default_str();
  command_->add_option("--c1-over-Eprime", c1_over_Eprime_, "c1/E' axis (H_mic/E' when c2 = 0)")
      ->capture_default_str();
  command_->add_option("--tolerance", tolerance_, "full model's relative accuracy (default 1e-3)");
  command_->add_option("--threads", threads_, "worker threads (0: every core)")->capture_default_str();
  command_->add_option("--out", out_, "HDF5 file to write (refused if it exists, unless --force)")->required();
  command_->add_flag("--force", force_, "overwrite an existing --out file");
  command_->add_flag("--json", json_, "print the counts per status as JSON");
}

int SweepCommand::run() const {
  SweepGrid grid{parse_grid_axis("--alpha", alpha_), parse_grid_axis("--tau", tau_),
                 parse_grid_axis("--c2", c2_), parse_grid_axis("--c1-over-Eprime", c1_over_Eprime_)};
  // Every axis value and option against the one table, before any case runs: a bad axis would
  // otherwise write a file whose every row is outside_validity.
  const std::pair<const char*, const ranges::Range*> axes[] = {
      {"--alpha", &ranges::alpha}, {"--tau", &ranges::tau}, {"--c2", &ranges::c2},
      {"--c1-over-Eprime", &ranges::c1_over_Eprime}};
  const std::vector<double>* values[] = {&grid.alpha, &grid.tau, &grid.c2, &grid.c1_over_Eprime};
  for (std::size_t a = 0; a < 4; ++a)
    for (const double v : *values[a]) in_range(axes[a].first, *axes[a].second, v);
  if (threads_ < 0 || threads_ > 1024) throw OptionError("--threads", "must be in [0, 1024]");
  SweepOptions options;
  options.threads = threads_;
  if (tolerance_) {
    try {
      options.model.tolerance = in_range(
          "--tolerance", ranges::tolerance,
          units::parse_quantity(*tolerance_, units::Dimension::dimensionless));
    } catch (const units::UnitError& e) {
      throw OptionError("--tolerance", e.what());
    }
  }
  const datasets::Overwrite overwrite = force_ ? datasets::Overwrite::allow : datasets::Overwrite::refuse;
  check_output_early("--out", out_, force_);

  // Each grid case is one row of the output and one full-model solve (costed at that).
  const std::uint64_t grid_cases = static_cast<std::uint64_t>(grid.alpha.size()) * grid.tau.size() *
                                   grid.c2.size() * grid.c1_over_Eprime.size();
  limits::require_within(limits::Kind::rows, grid_cases,
                         "a sweep of " + std::to_string(grid_cases) + " grid cases", kSweepSecondsPerCase);
  const std::vector<SweepCase> cases = sweep_cases(grid);
  const ProgressLine progress;
  options.progress = [&progress](std::size_t done, std::size_t total) {
    if (done % 64 == 0 || done == total) progress.show(fmt::format("sweep: {} of {} cases", done, total));
  };
  const auto start = std::chrono::steady_clock::now();
  const std::vector<SweepRecord> records = run_sweep(cases, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.finish();

  const std::string description = fmt::format(
      "alpha {}; tau {}; c2 {}; c1/E' {}; rho {} m, E' {} Pa; tolerance {}", alpha_, tau_, c2_,
      c1_over_Eprime_, options.rho_m, options.Eprime_Pa, options.model.tolerance);
  try {
    datasets::write_sweep_table(out_, to_table(records, description), overwrite);
  } catch (const datasets::DataError& e) {
    throw OptionError("--out", e.what());
  }
  std::map<std::string, int> counts;
  for (const SweepRecord& r : records) ++counts[std::string(to_string(r.result.report.status))];
  if (json_) {
    nlohmann::json j{{"cases", records.size()}, {"seconds", seconds}, {"out", out_}, {"status_counts", counts}};
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << fmt::format("sweep: {} cases in {:.2f} s -> {}\n", records.size(), seconds, out_);
    for (const auto& [status, n] : counts) std::cout << fmt::format("  {:<18} {}\n", status, n);
  }
  return exit_ok;
}

}  // namespace roughsphere::cli
