#include "roughsphere/scenes/toml_reader.hpp"

#include <cstring>
#include <cerrno>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

#include "roughsphere/datasets/toml_nesting.hpp"

namespace roughsphere::scenes {

TableReader::TableReader(const toml::value& table, std::string file, std::string prefix)
    : table_(table), file_(std::move(file)), prefix_(std::move(prefix)) {
  if (!table_.is_table()) fail_here("", "expected a table");
}

void TableReader::fail(const std::string& key, const toml::value& where, const std::string& message) const {
  throw SceneError(file_, line_of(where), key_path(key), message);
}

void TableReader::fail_here(const std::string& key, const std::string& message) const {
  throw SceneError(file_, line(), key_path(key), message);
}

void TableReader::allow_only(std::initializer_list<const char*> known) const {
  for (const auto& [k, v] : table_.as_table()) {
    bool ok = false;
    for (const char* name : known) ok = ok || k == name;
    if (ok) continue;
    std::string list;
    for (const char* name : known) list += (list.empty() ? "" : ", ") + std::string(name);
    fail(k, v, "unknown key (known here: " + list + ")");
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

toml::value parse_toml_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path, 0, "(file)", std::string("cannot be opened: ") + std::strerror(errno));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw SceneError(path, 0, "(file)", "read error");
  // toml11 recurses once per nesting level and would overflow the stack on a deeply nested file.
  if (const std::size_t line = datasets::toml_line_nesting_beyond(text))
    throw SceneError(path, line, "(syntax)",
                     "nested more than " + std::to_string(datasets::toml_nesting_limit) +
                         " levels deep (arrays, inline tables, dotted keys): not a scene or materials file");
  try {
    std::istringstream stream(text);
    return toml::parse(stream, path);
  } catch (const toml::syntax_error& e) {
    const std::string what = e.what();
    throw SceneError(path, e.location().line(), "(syntax)", "TOML syntax error: " + what.substr(0, what.find('\n')));
  } catch (const std::exception& e) {
    throw SceneError(path, 0, "(file)", e.what());
  }
}

}  // namespace roughsphere::scenes
