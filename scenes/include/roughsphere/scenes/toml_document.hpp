#pragma once
// A parsed TOML file with the line of every value in it, looked up in O(log n). toml11 3.7.1's
// location().line() counts newlines from the start of the file on every call, which made
// reading a scene of n contacts O(n^2); here each line is found once, when the file is read.
#include <cstddef>
#include <string>
#include <toml.hpp>
#include <utility>
#include <vector>

namespace roughsphere::scenes {

struct TomlDocument {
  toml::value root;
  std::size_t root_line = 1;
  /// (address, line) of every value below the root, sorted by address once filled (toml11 keeps
  /// arrays and tables on the heap, so the addresses survive moving the document; copying it
  /// would not: it is move-only). A sorted vector, not a hash map: 10^5 contacts are 10^6 values,
  /// and a node per value made the map a fifth of the reading time.
  std::vector<std::pair<const toml::value*, std::size_t>> lines;

  TomlDocument() = default;
  TomlDocument(TomlDocument&&) = default;
  TomlDocument& operator=(TomlDocument&&) = default;
  TomlDocument(const TomlDocument&) = delete;
  TomlDocument& operator=(const TomlDocument&) = delete;

  /// 1-based line where `v` starts (a [[table]]: its header); the root's line for the root.
  std::size_t line_of(const toml::value& v) const;

  /// Sorts `lines` by address, after the last add.
  void sort_lines();
  void add_line(const toml::value& v, std::size_t line) { lines.emplace_back(&v, line); }
};

/// The lines of a value toml11 parsed from `text`, found from toml11's regions in one pass.
TomlDocument index_toml11_lines(toml::value root, const std::string& text);

}  // namespace roughsphere::scenes
