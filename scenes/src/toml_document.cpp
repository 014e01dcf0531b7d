#include "roughsphere/scenes/toml_document.hpp"

#include <algorithm>
#include <functional>
#include <vector>

namespace roughsphere::scenes {

std::size_t TomlDocument::line_of(const toml::value& v) const {
  const auto it = std::lower_bound(lines.begin(), lines.end(), &v,
                                   [](const auto& entry, const toml::value* p) { return std::less<>()(entry.first, p); });
  return it != lines.end() && it->first == &v ? it->second : root_line;
}

void TomlDocument::sort_lines() {
  std::sort(lines.begin(), lines.end(),
            [](const auto& a, const auto& b) { return std::less<>()(a.first, b.first); });
}

namespace {

// The line of toml11's value `v` as its location().line() gives it (1 + the newlines before the
// start of its region), by a binary search in the offsets where lines start.
void index(const toml::value& v, const std::vector<std::size_t>& line_starts, TomlDocument& doc) {
  const auto* region = dynamic_cast<const toml::detail::region*>(toml::detail::get_region(v));
  if (region != nullptr && region->begin() != region->end()) {
    const auto offset = static_cast<std::size_t>(region->first() - region->begin());
    doc.add_line(v, static_cast<std::size_t>(std::upper_bound(line_starts.begin(), line_starts.end(), offset) -
                                            line_starts.begin()));
  } else {
    doc.add_line(v, v.location().line());
  }
  if (v.is_array())
    for (const toml::value& e : v.as_array()) index(e, line_starts, doc);
  if (v.is_table())
    for (const auto& [key, e] : v.as_table()) index(e, line_starts, doc);
}

}  // namespace

TomlDocument index_toml11_lines(toml::value root, const std::string& text) {
  std::vector<std::size_t> line_starts{0};
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') line_starts.push_back(i + 1);
  TomlDocument doc;
  doc.root = std::move(root);
  index(doc.root, line_starts, doc);
  doc.root_line = doc.lines.front().second;  // the root, indexed first
  doc.lines.erase(doc.lines.begin());
  doc.sort_lines();
  return doc;
}

}  // namespace roughsphere::scenes
