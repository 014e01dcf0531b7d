#include "roughsphere/scenes/toml_reader.hpp"

#include <cstring>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "roughsphere/datasets/toml_text.hpp"
#include "roughsphere/datasets/input_file.hpp"
#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/scenes/toml_subset.hpp"

namespace roughsphere::scenes {

TableReader::TableReader(const toml::value& table, const TomlDocument& doc, std::string file, std::string prefix)
    : table_(table), doc_(doc), file_(std::move(file)), prefix_(std::move(prefix)) {
  if (!table_.is_table()) fail_here("", "expected a table");
}

void TableReader::fail(const std::string& key, const toml::value& where, const std::string& message) const {
  throw SceneError(file_, line_of(where), key_path(key), message);
}

void TableReader::fail_here(const std::string& key, const std::string& message) const {
  throw SceneError(file_, line(), key_path(key), message);
}

namespace {
// A key as TOML would spell it: bare when it can be (flat_slope), else quoted with escapes ("" for
// the empty key, "a b", "tab\u0009"), so that an error always names a visible key.
std::string spelt_key(const std::string& key) {
  bool bare = !key.empty();
  for (const char ch : key)
    bare = bare && ((ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') ||
                    ch == '_' || ch == '-');
  if (bare) return key;
  std::string out = "\"";
  for (const char ch : key) {
    const auto byte = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (byte < 0x20 || byte == 0x7F) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04X", static_cast<unsigned>(byte));
      out += escaped;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}
}  // namespace

void TableReader::allow_only(std::initializer_list<const char*> known) const {
  for (const auto& [k, v] : table_.as_table()) {
    bool ok = false;
    for (const char* name : known) ok = ok || k == name;
    if (ok) continue;
    std::string list;
    for (const char* name : known) list += (list.empty() ? "" : ", ") + std::string(name);
    fail(spelt_key(k), v, "unknown key (known here: " + list + ")");
  }
}

bool TableReader::has(const std::string& key) const { return table_.as_table().count(key) != 0; }

const toml::value& TableReader::at(const std::string& key) const {
  const auto& t = table_.as_table();
  const auto it = t.find(key);
  if (it == t.end()) fail_here(key, "missing");
  return it->second;
}

double TableReader::quantity_of(const toml::value& v, const std::string& key, units::Dimension d) const {
  if (!v.is_string())
    fail(key, v, "expected a " + units::describe(d) + " as a string with its unit, e.g. \"" +
                     (d == units::Dimension::length     ? std::string("12.7mm")
                      : d == units::Dimension::pressure ? std::string("210GPa")
                                                        : std::string("100N")) +
                     "\" (accepted units: " + units::accepted_units(d) + ")");
  try {
    return units::parse_quantity(v.as_string().str, d);
  } catch (const units::UnitError& e) {
    fail(key, v, e.what());
  }
}

double TableReader::quantity(const std::string& key, units::Dimension d) const {
  return quantity_of(at(key), key, d);
}

double TableReader::number_of(const toml::value& v, const std::string& key) const {
  double x = 0.0;
  if (v.is_floating()) {
    x = v.as_floating();
  } else if (v.is_integer()) {
    x = static_cast<double>(v.as_integer());
  } else if (v.is_string()) {
    try {
      x = units::parse_quantity(v.as_string().str, units::Dimension::dimensionless);
    } catch (const units::UnitError& e) {
      fail(key, v, e.what());
    }
  } else {
    fail(key, v, "expected a dimensionless number");
  }
  if (!std::isfinite(x)) fail(key, v, "must be finite");
  return x;
}

double TableReader::number(const std::string& key) const { return number_of(at(key), key); }

std::string TableReader::string(const std::string& key) const {
  const toml::value& v = at(key);
  if (!v.is_string()) fail(key, v, "expected a string");
  return v.as_string().str;
}

bool TableReader::boolean(const std::string& key) const {
  const toml::value& v = at(key);
  if (!v.is_boolean()) fail(key, v, "expected true or false");
  return v.as_boolean();
}

TomlDocument parse_toml_file(const std::string& path) {
  std::string text;
  try {
    text = datasets::read_input_file(path);
  } catch (const datasets::DataError& e) {
    throw SceneError(path, 0, "(file)", e.detail());
  }
  if (auto doc = parse_toml_subset(text)) return std::move(*doc);
  try {
    return index_toml11_lines(datasets::parse_toml_text(text, path), text);
  } catch (const datasets::TomlTextError& e) {
    const bool syntax = e.kind() != datasets::TomlTextError::Kind::other;
    throw SceneError(path, e.line(), syntax ? "(syntax)" : "(file)", e.what());
  }
}

}  // namespace roughsphere::scenes
