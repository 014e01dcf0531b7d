#pragma once
// `roughsphere sweep`: the full plastic model over a grid of alpha, tau, c2 and c1/E', every core,
// results (inputs, outputs, status per case) into an HDF5 sweep table.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace roughsphere::cli {

class SweepCommand {
 public:
  explicit SweepCommand(CLI::App& app);
  bool selected() const { return command_->parsed(); }
  int run() const;

 private:
  CLI::App* command_;
  // Default grid: the one the shipped datasets/data/full-model-sweep.h5 was made with.
  std::string alpha_ = "log:0.001:100:26";
  std::string tau_ = "10,30,100,300,1000,3000,10000";
  std::string c2_ = "-0.3,-0.23,-0.1,0";
  std::string c1_over_Eprime_ = "0.01,0.02,0.05598214285714286,0.1";  // 6.27 GPa / 112 GPa third
  std::optional<std::string> tolerance_;
  int threads_ = 0;
  std::string out_;
  bool force_ = false;
  bool json_ = false;
};

}  // namespace roughsphere::cli
