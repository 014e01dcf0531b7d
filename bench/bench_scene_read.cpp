// Reading a scene file of 10^3, 10^4 and 10^5 contacts (issue 13: reading was quadratic, 10^5
// contacts over 120 s, half of it in toml11's line counting; the target is 10^5 in under 2 s).
// Only the reading is timed: the file is generated once per size into the temporary directory.
// Run with
//   bench/bench_scene_read --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
// and compare the per-contact time across sizes: linear reading keeps it flat.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "roughsphere/model/input_limits.hpp"
#include "roughsphere/scenes/materials.hpp"
#include "roughsphere/scenes/scene.hpp"
#include "roughsphere/scenes/shipped_files.hpp"

namespace {

using namespace roughsphere::scenes;

std::string scene_file(std::size_t contacts) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("roughsphere-bench-scene-" + std::to_string(contacts) + ".toml");
  std::ofstream out(path);
  out << "description = \"generated\"\ntolerance = 0.05\noutputs = [\"a_L\", \"P0\"]\n";
  for (std::size_t i = 0; i < contacts; ++i)
    out << "\n[[contact]]\nname = \"c" << i << "\"\nsphere = \"bearing_steel\"\nflat = \"AISI_304\"\n"
        << "radius = \"" << 1 + i % 20 << "mm\"\nsphere_roughness = \"0.1um\"\nflat_roughness = \""
        << 0.2 + 0.01 * double(i % 50) << "um\"\nloads = [\"10N\", \"100N\"]\n";
  return path.string();
}

void BM_read_scene(benchmark::State& state) {
  const auto contacts = static_cast<std::size_t>(state.range(0));
  const std::string path = scene_file(contacts);
  // 10^5 contacts of 2 loads are 2 10^5 cases, over the default --max-contacts (10^5): reading is
  // what is timed, so the limit is raised as a user would with the flag.
  roughsphere::limits::set_value(roughsphere::limits::Kind::contacts, 2 * contacts);
  const MaterialTable materials =
      read_material_table(std::string(shipped_scenes_dir()) + "/materials.toml");
  for (auto _ : state) {
    const Scene scene = read_scene(path, materials);
    benchmark::DoNotOptimize(scene.contacts.data());
    if (scene.contacts.size() != contacts) state.SkipWithError("wrong contact count");
  }
  state.counters["contacts"] = double(contacts);
  state.counters["per_contact"] =
      benchmark::Counter(double(contacts), benchmark::Counter::kIsIterationInvariantRate |
                                               benchmark::Counter::kInvert);
  std::filesystem::remove(path);
}
BENCHMARK(BM_read_scene)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
