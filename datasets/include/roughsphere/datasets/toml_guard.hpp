#pragma once
// A guard in front of toml11 (Debian 12 ships 3.7.1), for text that would crash it instead of
// giving a syntax error. Every TOML file this project reads (scenes, materials, data-set metadata,
// gates) goes through toml_guard_problem before toml::parse:
// - Nesting. toml11's parser and its value type recurse once per level (arrays, inline tables,
//   dotted keys, table headers), so "a = [[[[...]]]]" or "a.a.a... = 1" a few thousand levels deep
//   overflows the stack (seen: 2000 levels in a 4 KB file under the sanitizers, 30 000 in a
//   release build). The project's files nest a few levels; more than toml_nesting_limit is refused.
// - Invalid UTF-8. toml11 3.7.1 reads out of bounds while reporting invalid UTF-8 in a literal
//   string ('...' or '''...'''): upstream issue ToruNiina/toml11#199, fixed after 3.7.1. TOML
//   requires the whole file to be UTF-8, so invalid UTF-8 anywhere is refused first.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace roughsphere::datasets {

/// Far above any file of this project (3 levels), far below toml11's stack limits.
inline constexpr std::size_t toml_nesting_limit = 100;

/// The first line (1-based) at which `text` nests deeper than `limit` levels, or 0 when it does
/// not. The depth at a point is the number of open '[' and '{' (table headers included) plus the
/// number of '.' separators in the key or value being read, outside strings and comments; this
/// bounds the depth of the tables toml11 builds to about twice `limit`. A value such as "1.5"
/// counts one level: a float never comes near the limit.
std::size_t toml_line_nesting_beyond(std::string_view text, std::size_t limit = toml_nesting_limit);

/// The first line (1-based) holding a byte sequence that is not UTF-8 (RFC 3629: no overlong
/// forms, no surrogates, nothing above U+10FFFF), or 0 when `text` is UTF-8.
std::size_t first_line_not_utf8(std::string_view text);

struct TomlTextProblem {
  std::size_t line;     ///< 1-based
  std::string message;  ///< e.g. "not UTF-8 (a TOML file must be UTF-8 throughout)"
};

/// The first reason not to hand `text` to toml11 (invalid UTF-8, then nesting), or nullopt.
std::optional<TomlTextProblem> toml_guard_problem(std::string_view text);

}  // namespace roughsphere::datasets
