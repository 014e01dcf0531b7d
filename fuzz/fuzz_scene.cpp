// libFuzzer harness: scenes::read_scene with the shipped materials table, for any file content.
// Property: either a scene that keeps scene.hpp's promise of being "checked completely before any
// model runs" (at least one contact, each with at least one load, a tolerance in
// [smallest_tolerance, 1), outputs, finite effective properties that the model's own validate()
// accepts for every load, a valid microhardness on a rough contact), or a SceneError naming the
// scene file. Never a crash, a hang, or another exception escaping (toml11's syntax_error,
// std::out_of_range, the model's InvalidInput...).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input_file.hpp"
#include "roughsphere/model/contact.hpp"
#include "roughsphere/scenes/materials.hpp"
#include "roughsphere/scenes/scene.hpp"
#include "roughsphere/scenes/scene_error.hpp"
#include "roughsphere/scenes/shipped_files.hpp"

namespace {

using roughsphere::fuzz::require;

void check_scene(const roughsphere::scenes::Scene& s, const std::string& path) {
  require(s.file == path, "the scene names its file");
  require(!s.contacts.empty(), "a scene has at least one contact");
  for (const auto& c : s.contacts) {
    require(c.line > 0, "a contact knows its line");
    require(!c.loads_N.empty(), "a contact has at least one load");
    require(c.tolerance >= roughsphere::scenes::smallest_tolerance && c.tolerance < 1.0,
            "the tolerance is in [smallest_tolerance, 1)");
    require(!c.outputs.empty(), "a contact has outputs");
    require(std::isfinite(c.contact.rho_m) && std::isfinite(c.contact.Eprime_Pa) &&
                std::isfinite(c.contact.sigma_m) && std::isfinite(c.contact.slope),
            "effective properties are finite");
    if (c.contact.sigma_m > 0.0)
      require(std::isfinite(c.hardness.c1_Pa) && c.hardness.c1_Pa > 0.0 && c.hardness.c2 > -1.0 &&
                  c.hardness.c2 <= 0.0,
              "a rough contact has a valid microhardness");
    for (double F : c.loads_N) {
      require(std::isfinite(F) && F > 0.0, "loads are finite and > 0 N");
      roughsphere::ContactParameters p = c.contact;
      p.load_N = F;
      try {
        roughsphere::validate(p);
      } catch (const std::exception&) {
        require(false, "the model accepts every contact and load of a scene read without error");
      }
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roughsphere;
  static const scenes::MaterialTable materials =
      scenes::read_material_table(std::string(scenes::shipped_scenes_dir()) + "/materials.toml");
  const std::string path = fuzz::write_input("scene.toml", data, size).string();
  try {
    check_scene(scenes::read_scene(path, materials), path);
  } catch (const scenes::SceneError& e) {
    require(e.file() == path, "a SceneError names the scene file");
    require(!e.key().empty(), "a SceneError names the key");
  }
  return 0;
}
