// The parallel sweep runner: same records for any thread count, progress, failures recorded.
#include <catch2/catch.hpp>
#include <cmath>

#include "roughsphere/model/sweep.hpp"

using namespace roughsphere;

TEST_CASE("sweep: deterministic over thread counts, progress reported, bad cases recorded",
          "[full][sweep]") {
  SweepGrid grid;
  grid.alpha = {0.01, 0.3, 3.0};
  grid.tau = {50.0, 500.0};
  grid.c2 = {-0.23, 0.0};
  grid.c1_over_Eprime = {0.02, 0.06};
  std::vector<SweepCase> cases = sweep_cases(grid);
  REQUIRE(cases.size() == 24);
  CHECK(cases[1].c1_over_Eprime == 0.06);  // c1/E' varies fastest
  CHECK(cases[23].alpha == 3.0);
  cases.push_back({-1.0, 50.0, -0.23, 0.02});   // invalid alpha
  cases.push_back({1e3, 5.0, -0.23, 0.02});     // sigma = 40 rho: not a contact

  SweepOptions one;
  one.threads = 1;
  SweepOptions two = one;
  two.threads = 2;
  std::size_t calls = 0, last_done = 0, last_total = 0;
  two.progress = [&](std::size_t done, std::size_t total) {
    ++calls;
    CHECK(done == last_done + 1);  // serialised, in order
    last_done = done;
    last_total = total;
  };
  const auto a = run_sweep(cases, one);
  const auto b = run_sweep(cases, two);
  REQUIRE(a.size() == cases.size());
  REQUIRE(b.size() == cases.size());
  CHECK(calls == cases.size());
  CHECK(last_total == cases.size());
  int converged = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].inputs.alpha == cases[i].alpha);
    CHECK(a[i].result.report.status == b[i].result.report.status);
    CHECK(a[i].result.P0_ratio == b[i].result.P0_ratio);  // bitwise: same code, same inputs
    CHECK(a[i].result.a_L_ratio == b[i].result.a_L_ratio);
    CHECK(a[i].result.kappa_ratio == b[i].result.kappa_ratio);
    if (a[i].result.report.usable()) {
      ++converged;
      // The frame reproduces the requested groups.
      CHECK(a[i].result.groups.alpha == Approx(cases[i].alpha).epsilon(1e-12));
      CHECK(a[i].result.groups.tau == Approx(cases[i].tau).epsilon(1e-12));
    }
  }
  CHECK(converged >= 20);
  CHECK(a[24].result.report.status == Status::outside_validity);
  CHECK_THAT(a[24].result.report.message, Catch::Contains("alpha"));
  CHECK(a[25].result.report.status == Status::outside_validity);
  CHECK_THAT(a[25].result.report.message, Catch::Contains("sigma_m"));
}
