#include "roughsphere/datasets/toml_guard.hpp"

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

std::size_t first_line_not_utf8(std::string_view text) {
  std::size_t line = 1;
  auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  auto continuation = [&](std::size_t k, unsigned char lo = 0x80, unsigned char hi = 0xBF) {
    return k < text.size() && byte(k) >= lo && byte(k) <= hi;
  };
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char b = byte(i);
    std::size_t length = 0;
    if (b < 0x80) {
      length = 1;
    } else if (b >= 0xC2 && b <= 0xDF) {
      length = continuation(i + 1) ? 2 : 0;
    } else if (b >= 0xE0 && b <= 0xEF) {
      // E0: no overlong forms (A0..BF); ED: no UTF-16 surrogates (80..9F).
      const unsigned char lo = b == 0xE0 ? 0xA0 : 0x80, hi = b == 0xED ? 0x9F : 0xBF;
      length = continuation(i + 1, lo, hi) && continuation(i + 2) ? 3 : 0;
    } else if (b >= 0xF0 && b <= 0xF4) {
      // F0: no overlong forms (90..BF); F4: nothing above U+10FFFF (80..8F).
      const unsigned char lo = b == 0xF0 ? 0x90 : 0x80, hi = b == 0xF4 ? 0x8F : 0xBF;
      length = continuation(i + 1, lo, hi) && continuation(i + 2) && continuation(i + 3) ? 4 : 0;
    }
    if (length == 0) return line;
    if (b == '\n') ++line;
    i += length;
  }
  return 0;
}

std::optional<TomlTextProblem> toml_guard_problem(std::string_view text) {
  if (const std::size_t line = first_line_not_utf8(text))
    return TomlTextProblem{line, "not UTF-8 (a TOML file must be UTF-8 throughout)"};
  if (const std::size_t line = toml_line_nesting_beyond(text))
    return TomlTextProblem{line, "nested more than " + std::to_string(toml_nesting_limit) +
                                     " levels deep (arrays, inline tables, dotted keys)"};
  return std::nullopt;
}

}  // namespace roughsphere::datasets
