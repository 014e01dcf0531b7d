#include "roughsphere/scenes/run_scene.hpp"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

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
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t threads = std::min<std::size_t>(o.threads > 0 ? static_cast<std::size_t>(o.threads) : hw,
                                                    std::max<std::size_t>(1, cases.size()));
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex progress_mutex;
  auto worker = [&] {
    for (;;) {
      const std::size_t n = next.fetch_add(1);
      if (n >= cases.size()) return;
      solve(n);
      if (o.progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        o.progress(++done, cases.size());
      }
    }
  };
  if (threads == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  return out;
}

}  // namespace roughsphere::scenes
