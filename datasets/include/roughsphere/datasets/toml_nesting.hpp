#pragma once
// A guard in front of toml11: its parser and its value type recurse once per level of nesting
// (arrays, inline tables, dotted keys and table headers), so a file such as "a = [[[[...]]]]" or
// "a.a.a.a... = 1" a few thousand levels deep overflows the stack and crashes the process (seen:
// 2000 levels in a 4 KB file under the sanitizers; 30 000 levels in a release build). Every TOML
// file this project reads (scenes, materials, data-set metadata, gates) nests a few levels, so a
// file is refused before toml11 sees it when it nests deeper than toml_nesting_limit.
#include <cstddef>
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

}  // namespace roughsphere::datasets
