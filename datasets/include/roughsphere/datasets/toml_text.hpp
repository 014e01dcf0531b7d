#pragma once
// The one place this project calls toml::parse: the guard (toml_guard.hpp), then toml11's parser.
// Scenes, materials, data-set metadata and gates files all read through parse_toml_text, each
// turning a TomlTextError into its own error type. (toml11's parser is also the heaviest template
// in the build: about 15 s of compile time in every file that instantiates it.)
#include <cstddef>
#include <stdexcept>
#include <string>
#include <toml.hpp>

namespace roughsphere::datasets {

/// Why a TOML text was not parsed. what() is the message to show after the file name.
class TomlTextError : public std::runtime_error {
 public:
  enum class Kind {
    refused,  ///< the guard refused the text (invalid UTF-8, nesting too deep)
    syntax,   ///< toml11 reported a syntax error: "TOML syntax error: <its first line>"
    other     ///< toml11 failed otherwise (its message as it is)
  };
  TomlTextError(Kind kind, std::size_t line, const std::string& message)
      : std::runtime_error(message), kind_(kind), line_(line) {}
  Kind kind() const { return kind_; }
  /// 1-based, 0 when toml11 gave none.
  std::size_t line() const { return line_; }

 private:
  Kind kind_;
  std::size_t line_;
};

/// Parses `text` (the whole file) read from `path` (used in toml11's locations and messages).
/// Throws TomlTextError; never lets toml11 see text the guard refuses.
toml::value parse_toml_text(const std::string& text, const std::string& path);

}  // namespace roughsphere::datasets
