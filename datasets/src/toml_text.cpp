#include "roughsphere/datasets/toml_text.hpp"

#include <sstream>

#include "roughsphere/datasets/toml_guard.hpp"

namespace roughsphere::datasets {

toml::value parse_toml_text(const std::string& text, const std::string& path) {
  // Text that would crash toml11 (deep nesting, invalid UTF-8: see toml_guard.hpp).
  if (const auto problem = toml_guard_problem(text))
    throw TomlTextError(TomlTextError::Kind::refused, problem->line, problem->message);
  try {
    std::istringstream stream(text);
    return toml::parse(stream, path);
  } catch (const toml::syntax_error& e) {
    // toml11's message continues with an excerpt of the file on further lines: keep the first.
    const std::string what = e.what();
    throw TomlTextError(TomlTextError::Kind::syntax, e.location().line(),
                        "TOML syntax error: " + what.substr(0, what.find('\n')));
  } catch (const std::exception& e) {
    throw TomlTextError(TomlTextError::Kind::other, 0, e.what());
  }
}

}  // namespace roughsphere::datasets
