#include "roughsphere/scenes/materials.hpp"

#include "roughsphere/scenes/toml_reader.hpp"

namespace roughsphere::scenes {

const Material* MaterialTable::find(const std::string& name) const {
  const auto it = entries.find(name);
  return it == entries.end() ? nullptr : &it->second;
}

std::string MaterialTable::names() const {
  std::string s;
  for (const auto& [name, m] : entries) s += (s.empty() ? "" : ", ") + name;
  return s;
}

MaterialTable read_material_table(const std::string& path) {
  const TomlDocument doc = parse_toml_file(path);
  const toml::value& root = doc.root;
  MaterialTable table;
  table.file = path;
  for (const auto& [name, value] : root.as_table()) {
    if (!value.is_table())
      throw SceneError(path, doc.line_of(value), name, "expected a [" + name + "] table of material properties");
    const TableReader r(value, doc, path, name);
    r.allow_only({"description", "E", "nu", "elastic_source", "c1", "c2", "microhardness_source", "illustrative"});
    Material m;
    m.name = name;
    if (r.has("description")) m.description = r.string("description");
    m.elastic.E_Pa = r.quantity("E", units::Dimension::pressure);
    if (!(m.elastic.E_Pa > 0.0)) r.fail("E", r.at("E"), "must be > 0 Pa");
    m.elastic.nu = r.number("nu");
    if (!(m.elastic.nu > -1.0 && m.elastic.nu < 0.5)) r.fail("nu", r.at("nu"), "must be in (-1, 0.5)");
    m.elastic_source = r.string("elastic_source");
    if (m.elastic_source.empty()) r.fail("elastic_source", r.at("elastic_source"), "must name a source");
    const bool has_c1 = r.has("c1"), has_c2 = r.has("c2");
    if (has_c1 != has_c2) r.fail_here(has_c1 ? "c2" : "c1", "c1 and c2 come together (Eq. 6)");
    if (has_c1) {
      MicrohardnessParameters h{r.quantity("c1", units::Dimension::pressure), r.number("c2")};
      if (!(h.c1_Pa > 0.0)) r.fail("c1", r.at("c1"), "must be > 0 Pa");
      if (!(h.c2 > -1.0 && h.c2 <= 0.0)) r.fail("c2", r.at("c2"), "must be in (-1, 0]");
      m.microhardness = h;
      m.microhardness_source = r.string("microhardness_source");
      if (m.microhardness_source.empty())
        r.fail("microhardness_source", r.at("microhardness_source"), "must name a source");
      m.illustrative = r.has("illustrative") && r.boolean("illustrative");
    } else if (r.has("microhardness_source") || r.has("illustrative")) {
      r.fail_here("c1", "microhardness_source or illustrative given without c1 and c2");
    }
    table.entries.emplace(name, std::move(m));
  }
  if (table.entries.empty()) throw SceneError(path, 1, "(file)", "no materials");
  return table;
}

}  // namespace roughsphere::scenes
