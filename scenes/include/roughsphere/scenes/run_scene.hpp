#pragma once
// Runs every (contact, load) of a scene: selection, then evaluation, in parallel on every core.
// The answers are in scene order (contact by contact, loads in order) whatever the thread count,
// and each case is computed by the same code, so the output is deterministic.
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "roughsphere/scenes/error_envelope.hpp"
#include "roughsphere/scenes/evaluate_case.hpp"
#include "roughsphere/scenes/scene.hpp"

namespace roughsphere::scenes {

struct RunOptions {
  std::optional<Model> forced;  ///< --model: use this model everywhere
  int threads = 0;              ///< 0 = std::thread::hardware_concurrency()
  /// (cases done, total), from worker threads but never concurrently.
  std::function<void(std::size_t, std::size_t)> progress;
};

/// Throws SceneError (file, line, key) if a forced model cannot give an output a contact asks
/// for: Hertz and the compact model give no profiles and no real contact area fraction.
void check_forced_model(const Scene& scene, Model forced);

std::vector<CaseAnswer> run_scene(const Scene& scene, const ErrorEnvelope& envelope, const RunOptions& options);

}  // namespace roughsphere::scenes
