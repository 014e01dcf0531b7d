#pragma once
// `roughsphere report [--data FILE]... [--coefficients FILE] [--baseline FILE] [--gates FILE]
// [--allow-missing SET[/QUANTITY]]... --out DIR`: the validation report and its accuracy gates (exit 1 when a gate fails).
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace roughsphere::cli {

class ReportCommand {
 public:
  explicit ReportCommand(CLI::App& app);
  bool selected() const { return command_->parsed(); }
  int run() const;

 private:
  CLI::App* command_;
  std::vector<std::string> data_;
  std::vector<std::string> allow_missing_;
  std::optional<std::string> sweep_, coefficients_, baseline_, gates_;
  std::string out_;
  bool force_ = false;
  bool no_speed_ = false;
  bool no_uncertainty_ = false;
  bool no_default_gates_file_ = false;
};

}  // namespace roughsphere::cli
