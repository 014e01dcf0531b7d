#pragma once
// Reads one TOML table of a scene or materials file strictly: only the keys it knows, each of the
// type it expects, dimensional quantities as strings with their unit ("12.7mm", "210GPa"), and
// every problem thrown as a SceneError naming file, line and dotted key.
#include <initializer_list>
#include <optional>
#include <string>
#include <toml.hpp>
#include <vector>

#include "roughsphere/scenes/scene_error.hpp"
#include "roughsphere/scenes/toml_document.hpp"
#include "roughsphere/units/units.hpp"

namespace roughsphere::scenes {

class TableReader {
 public:
  /// `table` must be a TOML table of `doc`; `prefix` is its dotted path ("contact[2]", "" for the root).
  TableReader(const toml::value& table, const TomlDocument& doc, std::string file, std::string prefix);

  /// Throws on the first key not in `known`, listing the known ones.
  void allow_only(std::initializer_list<const char*> known) const;

  bool has(const std::string& key) const;
  /// The value at `key`; throws "missing" at the table's line if absent.
  const toml::value& at(const std::string& key) const;

  /// A dimensional quantity: a string with a unit the units library knows. A bare number is
  /// refused (a radius of 12.7 is 12.7 m: a unit slip waiting to happen).
  double quantity(const std::string& key, units::Dimension d) const;
  double quantity_of(const toml::value& v, const std::string& key, units::Dimension d) const;
  /// A dimensionless number: a TOML float or integer, or a string such as "1e-3".
  double number(const std::string& key) const;
  double number_of(const toml::value& v, const std::string& key) const;
  std::string string(const std::string& key) const;
  bool boolean(const std::string& key) const;

  std::size_t line_of(const toml::value& v) const { return doc_.line_of(v); }
  std::size_t line() const { return line_of(table_); }
  std::string key_path(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
  [[noreturn]] void fail(const std::string& key, const toml::value& where, const std::string& message) const;
  [[noreturn]] void fail_here(const std::string& key, const std::string& message) const;
  const std::string& file() const { return file_; }
  const toml::value& table() const { return table_; }
  const TomlDocument& doc() const { return doc_; }

 private:
  const toml::value& table_;
  const TomlDocument& doc_;
  std::string file_;
  std::string prefix_;
};

/// Parses a TOML file: with the subset reader (toml_subset.hpp) when it can, else with toml11. A
/// syntax error becomes a SceneError with the file and line.
TomlDocument parse_toml_file(const std::string& path);

}  // namespace roughsphere::scenes
