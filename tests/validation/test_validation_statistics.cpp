// V&V 20 statistics of a set and of a pool (validation_statistics.hpp), on hand-made points whose
// numbers follow from the formulas by hand.
#include <catch2/catch.hpp>
#include <cmath>

#include "roughsphere/validation/validation_statistics.hpp"

using namespace roughsphere::validation;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

/// n points with D = 1 m, S = 1 + E, u_D = uD, and one input "sigma" of effect e (m) each.
ModelComparison set_of(int n, double E, double uD, std::optional<double> e, double u_num = 0.0) {
  ModelComparison c;
  c.set = "s";
  c.model = "compact";
  for (int i = 0; i < n; ++i) {
    PointComparison p;
    p.D_m = 1.0;
    p.S_m = 1.0 + E;
    p.solved = true;
    p.u_D_m = uD;
    p.u_num_m = u_num;
    if (e) {
      p.u_input_m = std::abs(*e);
      p.input_effects = {{"sigma", *e}};
    }
    c.points.push_back(p);
  }
  if (!e) c.unknown_inputs = {"sigma"};
  return c;
}

}  // namespace

TEST_CASE("one set: u_D of the mean shrinks as 1/sqrt(n), u_input and u_num do not") {
  // 4 points, E = 2.9 %, u_D = 2 %, input effect 1 %, u_num 0.5 %:
  // u_D(mean) = 2 % / sqrt(4) = 1 %; u_input = 1 % (fully correlated); u_num = 0.5 %;
  // u_val = sqrt(1 + 1 + 0.25) % = 1.5 %; interval 2.9 -+ 3 %; |E| <= 3 %: not established.
  const ValidationStatistics s = validation_statistics(set_of(4, 0.029, 0.02, 0.01, 0.005));
  CHECK(s.points == 4);
  CHECK_THAT(s.mean_E, WithinRel(0.029, 1e-9));
  CHECK_THAT(s.u_D, WithinRel(0.01, 1e-12));
  CHECK_THAT(*s.u_input, WithinRel(0.01, 1e-12));
  CHECK_THAT(*s.u_num, WithinRel(0.005, 1e-12));
  CHECK_THAT(s.u_val, WithinRel(0.015, 1e-9));
  CHECK_THAT(s.low, WithinAbs(-0.001, 1e-9));
  CHECK_THAT(s.high, WithinRel(0.059, 1e-9));
  // Per point u_val = sqrt(2^2 + 1^2 + 0.5^2) % = 2.29 %, 2 u_val = 4.58 % > 2.9 %: all within.
  CHECK(s.within == 4);
  CHECK(s.fraction_within == 1.0);
  CHECK(s.verdict == Verdict::no_error_established);
  REQUIRE(s.inputs.size() == 1);
  CHECK(s.inputs[0].key == "sigma");
  CHECK(s.inputs[0].share == 1.0);

  // 16 points: u_D(mean) = 0.5 %, u_val = sqrt(0.25 + 1 + 0.25) % = 1.22 %, 2 u_val = 2.45 % < 2.9 %.
  const ValidationStatistics t = validation_statistics(set_of(16, 0.029, 0.02, 0.01, 0.005));
  CHECK_THAT(t.u_val, WithinRel(std::sqrt(1.5e-4), 1e-9));
  CHECK(t.verdict == Verdict::error_established);
}

TEST_CASE("input effects of opposite sign across the points cancel in the mean (correlated)") {
  ModelComparison c = set_of(2, 0.0, 0.0, 0.01);
  c.points[1].input_effects[0].effect_m = -0.01;
  const ValidationStatistics s = validation_statistics(c);
  CHECK_THAT(*s.u_input, WithinAbs(0.0, 1e-15));
}

TEST_CASE("an unknown u_input: u_val is a lower bound; only a covered E gives a verdict") {
  const ValidationStatistics small = validation_statistics(set_of(4, 0.01, 0.02, std::nullopt));
  CHECK_FALSE(small.u_input);
  CHECK_FALSE(small.complete());
  CHECK(small.unknown_inputs == std::vector<std::string>{"sigma"});
  CHECK(small.verdict == Verdict::no_error_established);  // 1 % <= 2 x 1 %
  const ValidationStatistics large = validation_statistics(set_of(4, 0.05, 0.02, std::nullopt));
  CHECK(large.verdict == Verdict::undetermined);  // 5 % > 2 %, but u_input could cover it
}

TEST_CASE("unsolved points are counted, not used; a set with none solved is undetermined") {
  ModelComparison c = set_of(3, 0.01, 0.02, 0.0);
  c.points[0].solved = false;
  c.points[0].S_m = std::nan("");
  const ValidationStatistics s = validation_statistics(c);
  CHECK(s.points == 2);
  CHECK(s.failed_points == 1);
  for (auto& p : c.points) p.solved = false;
  CHECK(validation_statistics(c).verdict == Verdict::undetermined);
}

TEST_CASE("a pool: sets independent, weighted by their points") {
  const ValidationStatistics a = validation_statistics(set_of(4, 0.03, 0.02, 0.01));  // u_val^2 = 2e-4
  const ValidationStatistics b = validation_statistics(set_of(12, -0.01, 0.02, 0.01));
  const ValidationStatistics p = pool_statistics({a, b});
  CHECK(p.points == 16);
  // mean = (4 x 3 % - 12 x 1 %) / 16 = 0
  CHECK_THAT(p.mean_E, WithinAbs(0.0, 1e-12));
  // u_input^2 = (4/16)^2 (1 %)^2 + (12/16)^2 (1 %)^2 = 0.625 (1 %)^2
  CHECK_THAT(*p.u_input, WithinRel(0.01 * std::sqrt(0.625), 1e-12));
  // u_D^2 = (1/4)^2 (1 %)^2 + (3/4)^2 (2 %/sqrt(12))^2 = (1/16 + 3/16) (1 %)^2
  CHECK_THAT(p.u_D, WithinRel(0.01 * std::sqrt(0.25), 1e-9));
  CHECK(p.within == a.within + b.within);
}
