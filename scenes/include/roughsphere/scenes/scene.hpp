#pragma once
// A scene: one or more contacts (two bodies, roughness, microhardness, loads), the outputs wanted
// and the relative tolerance, read from TOML and checked completely before any model runs.
//
//   tolerance = 0.05                 # relative, for every contact unless it says otherwise
//   outputs = ["a_L", "P0", "kappa"]
//   [[contact]]
//   name = "ball on race"
//   sphere = "bearing_steel"         # a name from the materials table, or { E = "210GPa", nu = 0.3 }
//   flat = "AISI_304"
//   radius = "6.35mm"                # sphere radius; flat_radius optional (default: flat)
//   sphere_roughness = "0.05um"      # RMS; combined by root-sum-square
//   flat_roughness = "0.8um"
//   sphere_slope = 0.01              # mean absolute slopes, optional: Lambert-Fletcher if absent
//   flat_slope = 0.09
//   microhardness = { c1 = "6.27GPa", c2 = -0.23 }   # optional: the flat material's entry
//   load = "100N"    # or loads = ["10N", "100N"], or load_sweep = { from = "1N", to = "1kN", count = 7 }
#include <string>
#include <vector>

#include "roughsphere/model/cmy_plastic_law.hpp"
#include "roughsphere/model/contact.hpp"
#include "roughsphere/scenes/materials.hpp"
#include "roughsphere/scenes/outputs.hpp"

namespace roughsphere::scenes {

/// The smallest tolerance any model can meet: the full model's finest grid setting
/// (FullModelOptions::tolerance is in [1e-6, 0.1]).
inline constexpr double smallest_tolerance = 1e-6;

struct SceneContact {
  std::string name;
  std::size_t line = 0;           ///< line of the [[contact]] table
  ContactParameters contact;      ///< effective properties; load_N is set per load
  MicrohardnessParameters hardness;
  std::string hardness_source;    ///< "scene" or the material's microhardness_source
  std::string sphere_material, flat_material;  ///< table names, or "(by value)"
  std::vector<double> loads_N;    ///< at least one
  OutputSet outputs;
  double tolerance = 0.0;         ///< relative
};

struct Scene {
  std::string file;
  std::vector<SceneContact> contacts;
  std::size_t cases() const;  ///< contacts x loads
};

/// Reads and checks a scene. Every problem (syntax, unknown key, unknown material, missing
/// load, wrong unit, a tolerance below smallest_tolerance, a contact the model refuses) throws
/// SceneError with file, line and key.
Scene read_scene(const std::string& path, const MaterialTable& materials);

}  // namespace roughsphere::scenes
