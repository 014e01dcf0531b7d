// The shipped F_{3/2} table (model/src/normal_moment_3_2_table.inc, written by
// scripts/generate_normal_moment_table.sh) is what the quadrature gives today, node by node.
#include <catch2/catch.hpp>
#include <cmath>

#include "roughsphere/model/normal_moment_table.hpp"
#include "roughsphere/model/normal_moments.hpp"

using namespace roughsphere;

TEST_CASE("the shipped normal-moment table matches its quadrature at every node") {
  const NormalMomentNode* shipped = shipped_normal_moment_table();
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < normal_moment_table_size; ++i) {
    const NormalMomentNode q = normal_moment_node_by_quadrature(i);
    // 1e-13 relative: far tighter than the table's own interpolation error (about 1e-11), loose
    // enough for another compiler's last-bit rounding; a changed quadrature or span fails here.
    auto same = [](double a, double b) { return std::abs(a - b) <= 1e-13 * std::max(std::abs(a), std::abs(b)); };
    if (!same(shipped[i].g, q.g) || !same(shipped[i].dg, q.dg) || !same(shipped[i].d2g, q.d2g)) {
      ++mismatches;
      UNSCOPED_INFO("node " << i << ": g " << shipped[i].g << " vs " << q.g);
    }
  }
  CHECK(mismatches == 0);
}

TEST_CASE("the table gives the closed form of F_3/2 at h = 0") {
  // F_n(0) = int_0^inf x^n phi(x) dx = 2^(n/2) Gamma((n + 1)/2) / (2 sqrt(pi)), n = 3/2.
  const double exact = std::pow(2.0, 0.75) * std::tgamma(1.25) / (2.0 * std::sqrt(M_PI));
  const std::size_t node = static_cast<std::size_t>(-normal_moment_table_lo / normal_moment_table_step);
  CHECK(shipped_normal_moment_table()[node].g == Approx(exact).epsilon(1e-13));
  CHECK(normal_moment_3_2(0.0).value == Approx(exact).epsilon(1e-13));
  // dF_{3/2}/dh = -1.5 F_{1/2}(0), F_{1/2}(0) = 2^(1/4) Gamma(3/4) / (2 sqrt(pi)).
  CHECK(normal_moment_3_2(0.0).derivative ==
        Approx(-1.5 * std::pow(2.0, 0.25) * std::tgamma(0.75) / (2.0 * std::sqrt(M_PI))).epsilon(1e-12));
}
