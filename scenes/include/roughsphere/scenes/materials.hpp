#pragma once
// The materials table (scenes/materials.toml): elastic constants and, where known, the Vickers
// microhardness correlation of Eq. 6, each with its source stated. Data, not physics: users edit
// it or give a material by value in the scene.
#include <map>
#include <optional>
#include <string>

#include "roughsphere/model/cmy_plastic_law.hpp"
#include "roughsphere/model/contact.hpp"

namespace roughsphere::scenes {

struct Material {
  std::string name;
  std::string description;
  ElasticMaterial elastic;                ///< E (Pa) and nu
  std::string elastic_source;
  std::optional<MicrohardnessParameters> microhardness;  ///< c1 (Pa), c2, when the table has them
  std::string microhardness_source;
  bool illustrative = false;  ///< the microhardness is an order-of-magnitude placeholder
};

struct MaterialTable {
  std::string file;
  std::map<std::string, Material> entries;

  const Material* find(const std::string& name) const;
  /// "AISI_304, bearing_steel, ..." for error messages.
  std::string names() const;
};

/// Reads and checks a materials file: every entry needs E, nu and elastic_source; c1 and c2 come
/// together with microhardness_source; unknown keys, bad units and out-of-range values are
/// refused with file, line and key (SceneError).
MaterialTable read_material_table(const std::string& path);

}  // namespace roughsphere::scenes
