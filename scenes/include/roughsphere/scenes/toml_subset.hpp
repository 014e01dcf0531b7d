#pragma once
// A small linear reader for the subset of TOML that scene and materials files use, because
// toml11 3.7.1's parser takes ~170 us per scene contact (it builds a full error message for each
// failed attempt inside parse_simple_key): 10^5 contacts took ~17 s, this reads them in well
// under a second. The subset:
//   # comments, blank lines
//   key = value                    bare keys only (A-Z a-z 0-9 _ -), no dotted or quoted keys
//   [name] and [[name]]            top-level tables and arrays of tables, bare names
//   "basic strings"                escapes \b \t \n \f \r \" \\ \uXXXX \UXXXXXXXX
//   integers, floats               decimal (no underscores, hex, inf or nan), true, false
//   [arrays]                       of one value type, over several lines, trailing comma allowed
//   { inline = "tables" }          on one line
// Anything else, and every error (a duplicate key, a bad value), returns nullopt: the caller then
// parses with toml11, so that TOML outside the subset still reads and every error message is
// toml11's, as before.
#include <optional>
#include <string_view>

#include "roughsphere/scenes/toml_document.hpp"

namespace roughsphere::scenes {

/// The document `text` holds, with toml11's types (the same toml::value toml::parse would give)
/// and lines, or nullopt when `text` is not in the subset or not valid TOML.
std::optional<TomlDocument> parse_toml_subset(std::string_view text);

}  // namespace roughsphere::scenes
