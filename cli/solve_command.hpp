#pragma once
// `roughsphere solve --model hertz|compact|full|gt ...`: one contact, one model.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "contact_options.hpp"
#include "full_model_options.hpp"
#include "solve_batch_command.hpp"
#include "uncertainty_options.hpp"

namespace roughsphere::cli {

class SolveCommand {
 public:
  explicit SolveCommand(CLI::App& app);
  bool selected() const { return command_->parsed(); }
  int run() const;

 private:
  CLI::App* command_;
  ContactOptions contact_;
  FullModelCliOptions full_;
  UncertaintyCliOptions uncertainty_;
  std::string model_ = "compact";
  std::string radius_correlation_ = "eq18";
  std::optional<std::string> coefficients_file_;  ///< from `roughsphere fit --out`
  bool json_ = false;
  SolveBatchOptions batch_;  ///< --batch FILE: a table of contacts (solve_batch_command.hpp)
};

}  // namespace roughsphere::cli
