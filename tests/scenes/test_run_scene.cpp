// run_scene: answers in scene order and identical for 1 and 2 threads (each case is computed by
// the same code whatever the thread count), progress reported once per case.
#include <catch2/catch.hpp>

#include "roughsphere/scenes/run_scene.hpp"
#include "scene_test_support.hpp"

using namespace roughsphere;
using namespace roughsphere::scenes;

TEST_CASE("run_scene is deterministic: the same answers, in scene order, on 1 and 2 threads") {
  OutputSet o;
  for (Output x : {Output::a_L, Output::P0, Output::kappa}) o.add(x);
  const Scene s = roughsphere::test::spread_scene(60, 0.05, 23, o);
  RunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  std::size_t calls = 0, last = 0;
  two.progress = [&](std::size_t done, std::size_t total) {
    ++calls;
    CHECK(done == last + 1);  // never concurrently, one call per case
    CHECK(total == 60);
    last = done;
  };
  const auto a = run_scene(s, roughsphere::test::shipped_envelope(), one);
  const auto b = run_scene(s, roughsphere::test::shipped_envelope(), two);
  REQUIRE(a.size() == 60);
  REQUIRE(b.size() == 60);
  CHECK(calls == 60);
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO(i);
    CHECK(a[i].contact_index == i);  // one load per contact: answer i is contact i
    CHECK(b[i].contact_index == i);
    CHECK(a[i].selection.model == b[i].selection.model);
    CHECK(a[i].a_L_m == b[i].a_L_m);  // bit for bit
    CHECK(a[i].P0_Pa == b[i].P0_Pa);
    CHECK(a[i].kappa_m == b[i].kappa_m);
  }
}
