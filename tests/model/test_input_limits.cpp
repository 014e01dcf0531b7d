// The limits table (issue 13): a count over its limit is refused with the estimate and the flag,
// a count at the limit passes, and a raised limit is obeyed.
#include <catch2/catch.hpp>

#include "roughsphere/model/input_limits.hpp"
#include "roughsphere/model/invalid_input.hpp"

using namespace roughsphere;

TEST_CASE("every limit refuses one over its value, names its flag and says how to raise it") {
  limits::reset_values();
  for (const limits::Limit& l : limits::table()) {
    INFO(l.flag);
    CHECK(limits::value(l.kind) == l.default_value);
    CHECK_NOTHROW(limits::require_within(l.kind, l.default_value, "at the limit"));
    try {
      limits::require_within(l.kind, l.default_value + 1, "one over");
      FAIL("not refused");
    } catch (const InvalidInput& e) {
      CHECK(e.parameter() == std::string(l.flag));
      const std::string text = e.what();
      CHECK_THAT(text, Catch::StartsWith("one over would take about"));
      CHECK_THAT(text, Catch::Contains("the limit is " + std::string(l.flag) + " " +
                                       std::to_string(l.default_value) + "; raise it to run anyway"));
    }
  }
}

TEST_CASE("a raised or lowered limit is the one enforced") {
  limits::reset_values();
  limits::set_value(limits::Kind::rows, 10);
  CHECK_NOTHROW(limits::require_within(limits::Kind::rows, 10, "x"));
  CHECK_THROWS_WITH(limits::require_within(limits::Kind::rows, 11, "t.csv has 11 rows"),
                    Catch::Contains("the limit is --max-rows 10"));
  limits::set_value(limits::Kind::rows, 5000000);
  CHECK_NOTHROW(limits::require_within(limits::Kind::rows, 3000000, "x"));
  limits::reset_values();
  CHECK_THROWS(limits::require_within(limits::Kind::rows, 3000000, "x"));
}

TEST_CASE("the estimate is the count times the measured cost (squared for the full model's nodes)") {
  limits::reset_values();
  // 2e9 quadrature points at the table's 120 us each: 2.4e5 s = 66.7 h = 2.78 days.
  CHECK_THROWS_WITH(limits::require_within(limits::Kind::quadrature_points, 2000000000,
                                           "fit --quadrature-points 2000000000"),
                    "fit --quadrature-points 2000000000 would take about 2.78 days (estimate: 120 us "
                    "per point); the limit is --max-quadrature-points 100000; raise it to run anyway");
  // 10000 nodes at 6.1 us x N^2: 610 s = 10.2 min.
  CHECK_THROWS_WITH(limits::require_within(limits::Kind::nodes, 10000, "--nodes 10000"),
                    Catch::StartsWith("--nodes 10000 would take about 10.2 min (estimate: 6.1 us x nodes^2)"));
  // A caller's own cost replaces the table's: 3000 sweep cases at 30 ms = 90 s.
  limits::set_value(limits::Kind::rows, 100);
  CHECK_THROWS_WITH(limits::require_within(limits::Kind::rows, 3000, "sweep", 30e-3),
                    Catch::StartsWith("sweep would take about 1.5 min (estimate: 30 ms per row)"));
  limits::reset_values();
}
