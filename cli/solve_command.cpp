#include "solve_command.hpp"

#include <iostream>

#include "coefficients_file.hpp"
#include "exit_codes.hpp"
#include "option_error.hpp"
#include "roughsphere/model/invalid_input.hpp"
#include "roughsphere/model/compact.hpp"
#include "roughsphere/model/extended.hpp"
#include "output_options.hpp"
#include "roughsphere/model/grid_convergence.hpp"
#include "profile_csv.hpp"
#include "solution_summary.hpp"
#include "uncertainty_output.hpp"

namespace roughsphere::cli {

SolveCommand::SolveCommand(CLI::App& app) {
  command_ = app.add_subcommand("solve", "solve one contact with one model");
  add_lock_timeout_option(*command_);
  command_->add_option("--model", model_,
                       "hertz | compact | extended (closed form fitted to full; --c1 --c2 or --Hmic) | full (plastic "
                       "asperities, Eqs. 3-11) | gt (Greenwood-Tripp)")
      ->check(CLI::IsMember({"hertz", "compact", "extended", "full", "gt"}))
      ->capture_default_str();
  contact_.register_on(*command_);
  full_.register_on(*command_);
  command_->add_option("--radius-correlation", radius_correlation_,
                       "compact model's contact radius: eq18 (Eq. 18) | alt (alternative)")
      ->check(CLI::IsMember({"eq18", "alt"}))
      ->capture_default_str();
  command_->add_option("--coefficients", coefficients_file_,
                       "compact, extended: correlation coefficients from this file (roughsphere fit "
                       "--out) instead of the paper's");
  command_->add_flag("--json", json_, "print one JSON object (the CLI contract)");
  uncertainty_.register_on(*command_);
  batch_.register_on(*command_);
}

int SolveCommand::run() const {
  if (batch_.requested()) return batch_.run(*command_, contact_, full_, model_, json_);
  full_.check_used_by(model_);
  uncertainty_.check();
  const ContactParameters contact = contact_.build();
  CompactOptions compact_options;
  compact_options.radius_correlation =
      radius_correlation_ == "alt" ? RadiusCorrelation::alt : RadiusCorrelation::eq18;
  if (coefficients_file_ && model_ == "compact")
    compact_options.coefficients = read_coefficients_file(*coefficients_file_).coefficients;
  SolutionSummary summary;
  std::optional<FullModelGridConvergence> grid;  // u_num of the numerical models
  if (model_ == "full" || model_ == "gt") {
    if (coefficients_file_)
      throw OptionError("--coefficients", "applies to --model compact or extended only (the full model has no correlations)");
    if (full_.profile) check_profile_target(*full_.profile, full_.force);  // fail before solving
    FullModelResult result;
    try {
      const FullModelOptions options = full_.options();
      if (model_ == "full") {
        const MicrohardnessParameters hardness = full_.hardness();
        result = solve_plastic(contact, hardness, options);
        summary = summarize_full(contact, result, hardness);
        if (result.report.usable())
          grid = plastic_grid_convergence(contact, hardness, options, result);
      } else {
        const GreenwoodTrippParameters summits = full_.summits();
        result = solve_greenwood_tripp(contact, summits, options);
        summary = summarize_greenwood_tripp(contact, result, summits);
        if (result.report.usable())
          grid = greenwood_tripp_grid_convergence(contact, summits, options, result);
      }
    } catch (const InvalidInput& e) {
      throw OptionError(full_option_for_parameter(e.parameter()), e.what());
    }
    if (full_.profile) {
      if (result.report.usable())
        write_profile_csv(*full_.profile, result.profiles, full_.force);
      else
        std::cerr << "roughsphere: no profile written: the solve is "
                  << to_string(result.report.status) << '\n';
    }
  } else if (model_ == "extended") {
    if (full_.profile) throw OptionError("--profile", "is used only with --model full or gt (the model is 'extended')");
    ExtendedOptions options;
    if (coefficients_file_) {
      const CoefficientsFile f = read_coefficients_file(*coefficients_file_);
      if (!f.extended)
        throw OptionError("--coefficients", *coefficients_file_ +
                                                ": has no coefficients.extended (write one with roughsphere fit "
                                                "--correlation extended)");
      options.coefficients = *f.extended;
    }
    const MicrohardnessParameters hardness = full_.hardness();
    ExtendedResult result;
    try {
      result = extended_model(contact, hardness, options);
    } catch (const InvalidInput& e) {
      throw OptionError(full_option_for_parameter(e.parameter()), e.what());
    }
    summary = summarize_extended(contact, result, hardness);
    summary.diagnostics["coefficients_source"] =
        coefficients_file_ ? nlohmann::json(*coefficients_file_) : nlohmann::json("shipped");
  } else if (model_ == "hertz") {
    if (coefficients_file_)
      throw OptionError("--coefficients", "applies to --model compact or extended only (Hertz has none)");
    summary = summarize_hertz(contact);
  } else {
    summary = summarize_compact(contact, compact_model(contact, compact_options));
    summary.diagnostics["coefficients_source"] =
        coefficients_file_ ? nlohmann::json(*coefficients_file_) : nlohmann::json("paper");
  }
  std::optional<PropagationOutcome> propagation;
  if (uncertainty_.requested()) {
    try {
      propagation = propagate(uncertainty_.problem(model_, contact_, contact, full_, compact_options),
                              uncertainty_.method, uncertainty_.samples, uncertainty_.seed);
    } catch (const InvalidInput& e) {
      const std::string& p = e.parameter();
      throw OptionError(p == "samples" ? "--samples" : p == "inputs" ? "--u-NAME" : "--u-" + p, e.what());
    }
  }
  if (json_) {
    nlohmann::json j = to_json(summary);
    if (grid) j["u_num"] = to_json(*grid);
    if (propagation) j["uncertainty"] = to_json(*propagation);
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << to_table(summary);
    if (grid) std::cout << to_table(*grid);
    if (propagation) std::cout << to_table(*propagation);
  }
  return summary.report.usable() ? exit_ok : exit_model_failed;
}

}  // namespace roughsphere::cli
