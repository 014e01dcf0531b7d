#pragma once
// The contact inputs shared by every subcommand that solves a contact (`solve`, later `sweep`):
// registered on a CLI11 subcommand, named after the paper's symbols, parsed with units.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "roughsphere/model/contact.hpp"
#include "roughsphere/units/units.hpp"

namespace roughsphere::cli {

struct ContactOptions {
  std::optional<std::string> rho, rho1, rho2;
  std::optional<std::string> Eprime, E1, nu1, E2, nu2;
  std::optional<std::string> sigma, slope, load;

  void register_on(CLI::App& command);

  /// Builds effective contact parameters; throws OptionError naming the option on missing,
  /// conflicting or invalid values.
  ContactParameters build() const;
};

/// Parses one option's value as a quantity of the given dimension; OptionError names the option.
double parse_option(const std::string& option, const std::string& text, units::Dimension dimension);

/// Maps a model parameter name (`sigma_m`) to the option that sets it (`--sigma`).
std::string option_for_parameter(const std::string& parameter);

}  // namespace roughsphere::cli
