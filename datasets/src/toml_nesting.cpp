#include "roughsphere/datasets/toml_nesting.hpp"

namespace roughsphere::datasets {
namespace {

// A scan position over the text that keeps the line number.
struct Cursor {
  std::string_view text;
  std::size_t i = 0;
  std::size_t line = 1;

  bool done() const { return i >= text.size(); }
  char peek() const { return text[i]; }
  bool starts_with(std::string_view s) const { return text.substr(i, s.size()) == s; }
  void advance() {
    if (text[i] == '\n') ++line;
    ++i;
  }
};

// Skips a string starting at the cursor (on its opening quote): basic "..." with backslash
// escapes, literal '...', and their multi-line forms """...""" and '''...'''. An unterminated
// single-line string ends at the line end (toml11 reports it).
void skip_string(Cursor& c) {
  const char quote = c.peek();
  const std::string_view triple = quote == '"' ? std::string_view("\"\"\"") : std::string_view("'''");
  const bool basic = quote == '"';
  if (c.starts_with(triple)) {
    for (int k = 0; k < 3; ++k) c.advance();
    while (!c.done() && !c.starts_with(triple)) {
      if (basic && c.peek() == '\\') {
        c.advance();
        if (c.done()) return;
      }
      c.advance();
    }
    // Up to two more quotes belong to the content ("""a""""" is a"").
    for (int k = 0; k < 3 && !c.done(); ++k) c.advance();
    return;
  }
  c.advance();
  while (!c.done() && c.peek() != quote && c.peek() != '\n') {
    if (basic && c.peek() == '\\') {
      c.advance();
      if (c.done() || c.peek() == '\n') return;
    }
    c.advance();
  }
  if (!c.done() && c.peek() == quote) c.advance();
}

}  // namespace

std::size_t toml_line_nesting_beyond(std::string_view text, std::size_t limit) {
  Cursor c{text};
  std::size_t open = 0;  // '[' and '{' not yet closed
  std::size_t dots = 0;  // '.' separators in the current key or value
  while (!c.done()) {
    const char ch = c.peek();
    if (ch == '"' || ch == '\'') {
      skip_string(c);  // quoted key parts keep the dotted run going
      continue;
    }
    if (ch == '#') {
      while (!c.done() && c.peek() != '\n') c.advance();
      continue;
    }
    if (ch == '[' || ch == '{') {
      ++open;
      dots = 0;
    } else if (ch == ']' || ch == '}') {
      if (open > 0) --open;
      dots = 0;
    } else if (ch == '\n' || ch == '=' || ch == ',') {
      dots = 0;
    } else if (ch == '.') {
      ++dots;
    }
    if (open + dots > limit) return c.line;
    c.advance();
  }
  return 0;
}

}  // namespace roughsphere::datasets
