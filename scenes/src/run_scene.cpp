#include "roughsphere/scenes/run_scene.hpp"

#include <algorithm>

#include "roughsphere/model/parallel_for.hpp"
#include "roughsphere/scenes/scene_error.hpp"

namespace roughsphere::scenes {

void check_forced_model(const Scene& scene, Model forced) {
  if (forced == Model::full) return;
  for (std::size_t i = 0; i < scene.contacts.size(); ++i)
    if (scene.contacts[i].outputs.needs_profiles())
      throw SceneError(scene.file, scene.contacts[i].line, "contact[" + std::to_string(i) + "].outputs",
                       "--model " + std::string(model_name(forced)) +
                           " gives no profiles and no real contact area fraction; use --model full or drop them");
}

std::vector<CaseAnswer> run_scene(const Scene& scene, const ErrorEnvelope& envelope, const RunOptions& o) {
  if (o.forced) check_forced_model(scene, *o.forced);
  struct Case {
    std::size_t contact, load;
  };
  std::vector<Case> cases;
  for (std::size_t i = 0; i < scene.contacts.size(); ++i)
    for (std::size_t j = 0; j < scene.contacts[i].loads_N.size(); ++j) cases.push_back({i, j});

  std::vector<CaseAnswer> out(cases.size());
  auto solve = [&](std::size_t n) {
    const SceneContact& sc = scene.contacts[cases[n].contact];
    ContactParameters c = sc.contact;
    c.load_N = sc.loads_N[cases[n].load];
    const Selection sel = select_model(envelope, envelope_point(c, sc.hardness), sc.outputs, sc.tolerance,
                                       c.sigma_m == 0.0, o.forced);
    out[n] = evaluate_case(sc, cases[n].contact, c.load_N, sel);
  };
  parallel_for(cases.size(), o.threads, solve, o.progress);
  return out;
}

}  // namespace roughsphere::scenes
