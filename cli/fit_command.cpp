#include "fit_command.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "coefficients_file.hpp"
#include "exit_codes.hpp"
#include "fit_extended.hpp"
#include "fit_points_source.hpp"
#include "fit_report_output.hpp"
#include "option_error.hpp"
#include "output_options.hpp"
#include "roughsphere/build_info.hpp"
#include "roughsphere/datasets/metadata.hpp"
#include "roughsphere/fitting/fit.hpp"
#include "roughsphere/model/input_limits.hpp"
#include "roughsphere/model/invalid_input.hpp"

namespace roughsphere::cli {
namespace {

/// Model errors name model parameters; say which option they came from.
std::string option_of(const std::string& parameter) {
  if (parameter == "loss_scale") return "--loss-scale";
  if (parameter == "eq18_branch_point") return "--branch-point";
  if (parameter.rfind("quadrature", 0) == 0) return "--quadrature-points";
  return "--data";
}

}  // namespace

FitCommand::FitCommand(CLI::App& app) {
  command_ = app.add_subcommand("fit", "refit the compact model's correlations (Ceres), with "
                                       "standard errors, and write a coefficients file");
  command_->add_option("--correlation", correlation_,
                       "eq17 | eq18 | eq20 | alt | all | extended (the extended model, from a full-model sweep)")
      ->required()
      ->check(CLI::IsMember({"eq17", "eq18", "eq20", "alt", "all", "extended"}));
  command_->add_option("--data", data_,
                       "table of points (CSV: set, alpha, tau, P0_ratio, a_L_ratio, "
                       "omega_b_edge_ratio, kappa_ratio, rel_uncertainty); not needed for eq20, "
                       "which then fits against Eq. 19's quadrature");
  command_->add_option("--meta", meta_,
                       "with --data POINTS.csv: the CSV is in `datasets import`'s format (table or "
                       "WebPlotDigitizer export) and this is its TOML metadata");
  command_->add_option("--set", sets_, "use only rows of this set (repeatable)");
  command_->add_option("--out", out_, "coefficients file to write (JSON)")->required();
  command_->add_option("--loss", loss_, "robust loss: none | huber | cauchy")
      ->check(CLI::IsMember({"none", "huber", "cauchy"}))
      ->capture_default_str();
  command_->add_option("--loss-scale", loss_scale_,
                       "robust loss scale in residual units (default: k * 1.4826 * MAD of the "
                       "least-squares residuals, k = 1.345 Huber, 2.385 Cauchy)");
  command_->add_option("--coefficients", start_file_,
                       "start from, and hold the unfitted correlations at, this coefficients file "
                       "(default: the paper's)");
  command_->add_flag("--continuous", continuous_,
                     "Eq. 18: make the branches meet at the branch point (c[1] derived)");
  command_->add_flag("--eq20-hertz-limit", hertz_limit_,
                     "Eq. 20: pin D(1) = 16/pi^2, the Hertz limit of Eq. 19 (c[1] derived)");
  command_->add_option("--branch-point", branch_point_, "Eq. 18's branch point in P0' (default 0.47)");
  command_->add_option("--quadrature-points", quadrature_points_,
                       "number of P0' values of Eq. 19's quadrature sweep (eq20 without data)")
      ->capture_default_str();
  command_->add_option("--max-iterations", max_iterations_, "Ceres iterations per fit, >= 1")
      ->capture_default_str();
  command_->add_flag("--absolute-sigma", absolute_sigma_,
                     "take the per-point uncertainties as absolute standard deviations: the "
                     "covariance (J^T J)^-1 is not scaled by the reduced chi-square (as "
                     "scipy.optimize.curve_fit's absolute_sigma=True; default: scaled)");
  command_->add_flag("--force", force_, "replace --out if it exists");
  add_lock_timeout_option(*command_);
  command_->add_flag("--json", json_, "print the fit report as one JSON object");
}

int FitCommand::run() const {
  if (correlation_ == "extended") {
    if (!data_) throw OptionError("--data", "required for --correlation extended (a full-model sweep, .h5)");
    if (loss_ != "none" || loss_scale_ || continuous_ || hertz_limit_ || branch_point_)
      throw OptionError("--correlation", "extended takes only --data, --set, --out, --coefficients, --force, --json");
    return run_fit_extended({*data_, sets_, out_, start_file_, force_, json_});
  }
  const fitting::CorrelationKind kind = fitting::parse_correlation_kind(correlation_);
  if (!data_ && kind != fitting::CorrelationKind::eq20)
    throw OptionError("--data", "required for --correlation " + correlation_ +
                                    " (only eq20 can fit without data, against Eq. 19's quadrature)");
  if (!data_ && !sets_.empty()) throw OptionError("--set", "needs --data");
  if (!data_ && meta_) throw OptionError("--meta", "needs --data (the CSV it describes)");
  if (max_iterations_ < 1)
    throw OptionError("--max-iterations", "--max-iterations " + std::to_string(max_iterations_) +
                                              " is out of range: it must be >= 1");
  // Eq. 19's quadrature (eq20 without --data): refused over its limit, with the estimate.
  if (!data_ && quadrature_points_ > 0)
    limits::require_within(limits::Kind::quadrature_points, static_cast<std::uint64_t>(quadrature_points_),
                           "fit --quadrature-points " + std::to_string(quadrature_points_));
  // Fail before fitting, not after, when the output would be refused (checked again on write).
  check_output_early("--out", out_, force_);

  fitting::FitOptions options;
  options.correlation = kind;
  options.loss = fitting::parse_loss_kind(loss_);
  options.loss_scale = loss_scale_;
  options.eq18_continuous = continuous_;
  options.eq20_hertz_limit = hertz_limit_;
  options.quadrature.points = quadrature_points_;
  options.max_iterations = max_iterations_;
  options.absolute_sigma = absolute_sigma_;
  if (start_file_) options.start = read_coefficients_file(*start_file_).coefficients;
  if (branch_point_) options.start.eq18_branch_point = *branch_point_;

  fitting::FitTable table;
  if (data_) table = load_fit_points(*data_, sets_, meta_);
  fitting::FitReport report;
  try {
    report = fitting::fit_correlations(table, options);
  } catch (const InvalidInput& e) {
    throw OptionError(option_of(e.parameter()), e.what());
  }

  CoefficientsFile file = coefficients_file_for(report);
  file.provenance["correlation"] = correlation_;
  file.provenance["data"] = data_ ? nlohmann::json(*data_) : nlohmann::json("Eq. 19 quadrature");
  file.provenance["sets"] = sets_;
  // Rows used: the table's (after --set), or the quadrature sweep's.
  file.provenance["points"] =
      data_ ? static_cast<int>(table.points.size())
            : (report.fits.empty() ? 0 : report.fits.front().point_count);
  file.provenance["loss"] = loss_;
  file.provenance["start"] = start_file_ ? nlohmann::json(*start_file_) : nlohmann::json("paper");
  file.provenance["git_commit"] = build_info::git_commit();
  file.provenance["roughsphere_version"] = build_info::version();
  file.provenance["created_utc"] = datasets::utc_now_iso8601();

  file.provenance["max_iterations"] = max_iterations_;
  file.provenance["absolute_sigma"] = absolute_sigma_;

  // Every fit usable: write. `all` with some fits not converged: write the converged ones (the
  // others keep their start values and are listed in provenance.not_converged), exit 3.
  const bool usable = report.usable();
  std::vector<const fitting::FitResult*> failed;
  for (const fitting::FitResult& f : report.fits)
    if (!f.usable()) failed.push_back(&f);
  const bool partial = !usable && kind == fitting::CorrelationKind::all && failed.size() < report.fits.size();
  const bool written = usable || partial;
  if (written) write_file_atomically(out_, to_json(file).dump(2) + "\n", force_);

  std::string hint;
  if (!failed.empty()) {
    for (const fitting::FitResult* f : failed)
      hint += (hint.empty() ? "" : "; ") + f->description + ": " +
              (f->report.usable() ? "no covariance (" + f->covariance_message + ")"
                                  : f->termination + " after " + std::to_string(f->iterations) + " iterations");
    hint = "not converged: " + hint + "; try --max-iterations " + std::to_string(std::max(1000, 5 * max_iterations_));
  }
  const std::vector<std::string> warnings = strong_correlation_warnings(report);
  for (const std::string& w : warnings) std::cerr << "roughsphere fit: warning: strongly correlated: " << w << '\n';

  if (json_) {
    nlohmann::json j = to_json(report);
    j["command"] = "fit";
    j["provenance"] = file.provenance;
    j["out"] = out_;
    j["written"] = written;
    j["hint"] = hint;
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << to_table(report);
    std::cout << weights_line(weights_json(report)) << '\n';
    for (const std::string& w : warnings) std::cout << "warning: strongly correlated: " << w << '\n';
    if (usable)
      std::cout << "coefficients written to " + out_ << '\n';
    else if (partial)
      std::cout << "coefficients of the converged fits written to " << out_ << " (" << hint << ")\n";
    else
      std::cout << "not every fit converged with a covariance: " << out_ << " not written ("
                << hint << ")\n";
  }
  if (!failed.empty()) std::cerr << "roughsphere fit: " << hint << '\n';
  return usable ? exit_ok : exit_model_failed;
}

}  // namespace roughsphere::cli
