#pragma once
// The options of `solve --model full` (plastic asperities: --c1 --c2, or --Hmic) and
// `solve --model gt` (Greenwood-Tripp: --mu, or --eta --beta), with the accuracy and profile
// options they share. Values are parsed with units; errors name the option.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "roughsphere/model/full_model.hpp"

namespace roughsphere::cli {

struct FullModelCliOptions {
  std::optional<std::string> c1, c2, Hmic;     // plastic (CMY) microhardness
  std::optional<std::string> mu, eta, beta;    // Greenwood-Tripp summits
  std::optional<std::string> tolerance;        // relative accuracy of P0', a_L', kappa'
  std::optional<int> intervals;                // grid override
  std::optional<std::string> profile;          // CSV file for the radial profiles
  bool force = false;                          // overwrite an existing profile file

  void register_on(CLI::App& command);

  /// OptionError if an option of these is given for a model that does not use it.
  void check_used_by(const std::string& model) const;

  MicrohardnessParameters hardness() const;   ///< from --c1 --c2 or --Hmic
  GreenwoodTrippParameters summits() const;   ///< from --mu or --eta --beta
  FullModelOptions options() const;           ///< tolerance, grid, profiles if --profile
};

/// Maps a model parameter name of the full model (`c1_Pa`, `mu`, `tolerance`...) to its option.
std::string full_option_for_parameter(const std::string& parameter);

}  // namespace roughsphere::cli
