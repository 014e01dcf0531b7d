#pragma once
// An error in what the user typed, tied to the option (or file) it came from.
#include <stdexcept>
#include <string>

namespace roughsphere::cli {

class OptionError : public std::runtime_error {
 public:
  OptionError(const std::string& option, const std::string& message)
      : std::runtime_error(option + ": " + message) {}
};

}  // namespace roughsphere::cli
