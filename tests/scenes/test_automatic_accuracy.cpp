// The claim of the scenes feature: on contacts spread over alpha 1e-3..10 (and over tau, c2 and
// the hardness, all off the envelope's grid nodes), the automatic answers are within the
// tolerance asked of the full model, every answer within the bound it reports, and the cheap
// models actually serve a good share of them (else the check would be empty).
#include <catch2/catch.hpp>
#include <cmath>

#include "roughsphere/scenes/run_scene.hpp"
#include "scene_test_support.hpp"

using namespace roughsphere;
using namespace roughsphere::scenes;

namespace {

double relative(const std::optional<double>& x, const std::optional<double>& ref) {
  REQUIRE(x);
  REQUIRE(ref);
  return std::abs(*x / *ref - 1.0);
}

OutputSet of(std::initializer_list<Output> list) {
  OutputSet s;
  for (Output o : list) s.add(o);
  return s;
}

/// Error of an answer against the reference over the outputs asked for.
double answer_error(const CaseAnswer& a, const CaseAnswer& f, const OutputSet& outputs) {
  double e = 0.0;
  if (outputs.has(Output::a_L)) e = std::max(e, relative(a.a_L_m, f.a_L_m));
  if (outputs.has(Output::P0)) e = std::max(e, relative(a.P0_Pa, f.P0_Pa));
  if (outputs.has(Output::gamma)) e = std::max(e, relative(a.gamma, f.gamma));
  if (outputs.has(Output::kappa)) e = std::max(e, relative(a.kappa_m, f.kappa_m));
  return e;
}

void check_scene(double tolerance, std::size_t n, std::uint64_t seed, const OutputSet& outputs,
                 double cheap_share) {
  const Scene s = roughsphere::test::spread_scene(n, tolerance, seed, outputs);
  const ErrorEnvelope& e = roughsphere::test::shipped_envelope();
  RunOptions automatic;
  RunOptions full;
  full.forced = Model::full;
  const auto a = run_scene(s, e, automatic);
  const auto f = run_scene(s, e, full);
  REQUIRE(a.size() == n);
  double worst = 0.0;
  int cheap = 0, compared = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (a[i].selection.model != Model::full) ++cheap;
    if (!f[i].report.usable()) continue;  // no reference here (the automatic answer is full too)
    ++compared;
    REQUIRE(a[i].report.usable());
    REQUIRE(a[i].selection.error_bound);
    const double err = answer_error(a[i], f[i], outputs);
    INFO("contact " << i << ": alpha " << a[i].groups.alpha << ", tau " << a[i].groups.tau << ", h " << a[i].h
                    << ", model " << model_name(a[i].selection.model) << ", bound " << *a[i].selection.error_bound
                    << ", error " << err);
    CHECK(err <= *a[i].selection.error_bound);
    worst = std::max(worst, err);
  }
  WARN("tolerance " << tolerance << ": " << cheap << " of " << n << " served by Hertz or the compact model; "
       << compared << " compared; largest error " << worst);
  CHECK(worst <= tolerance);
  CHECK(compared > 0);
  CHECK(compared > int(n) / 2);
  CHECK(cheap > cheap_share * double(n));
}

}  // namespace

TEST_CASE("automatic answers are within the tolerance of the full model over alpha 1e-3..10", "[accuracy]") {
  const OutputSet radius_pressure_compliance = of({Output::a_L, Output::P0, Output::kappa});
  // The cheap models' share below comes from the shipped envelope (about a third at 5 % for
  // a_L, P0, kappa); asking for gamma too leaves them far fewer contacts (gamma = 1.5 P0' a_L'^2 - 1
  // magnifies the other errors), which is why its share threshold is lower.
  SECTION("tolerance 5 %, a_L, P0, kappa") { check_scene(0.05, 400, 7, radius_pressure_compliance, 0.2); }
  SECTION("tolerance 10 %, a_L, P0, kappa") { check_scene(0.10, 400, 11, radius_pressure_compliance, 0.3); }
  SECTION("tolerance 5 %, every scalar") { check_scene(0.05, 400, 13, OutputSet::scalars(), 0.02); }
  SECTION("tolerance 2 %, a_L, P0, kappa") { check_scene(0.02, 400, 17, radius_pressure_compliance, 0.05); }
}
