#pragma once
// `roughsphere scene run FILE` (answer a scene with the cheapest adequate model) and
// `roughsphere scene envelope` (regenerate the envelope data the choice is based on).
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace roughsphere::cli {

class SceneCommand {
 public:
  explicit SceneCommand(CLI::App& app);
  bool selected() const { return command_->parsed(); }
  int run() const;

 private:
  int run_scene_file() const;
  int write_envelope() const;

  CLI::App* command_;
  CLI::App* run_;
  CLI::App* envelope_;
  // run
  std::string scene_file_;
  std::optional<std::string> out_;
  std::optional<std::string> model_;
  std::string materials_;
  std::string envelope_file_;
  int threads_ = 0;
  bool force_ = false;
  // envelope
  std::string sweep_file_;
  std::string envelope_out_;
  bool envelope_force_ = false;
};

}  // namespace roughsphere::cli
