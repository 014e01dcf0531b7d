// K(k) from the complementary modulus, against libstdc++'s comp_ellint_1 (independent
// implementation, same modulus convention) and the logarithmic asymptote near k = 1.
#include <catch2/catch.hpp>
#include <cmath>

#include "roughsphere/model/elliptic.hpp"

using namespace roughsphere;

TEST_CASE("K agrees with std::comp_ellint_1 across the modulus range") {
  double worst = 0.0, worst_k = 0.0;
  for (double k = 0.0; k < 0.9999; k += 0.0137) {
    const double err = std::abs(elliptic_K(k) / std::comp_ellint_1(k) - 1.0);
    if (err > worst) worst = err, worst_k = k;
  }
  INFO("max relative difference " << worst << " at k = " << worst_k);
  CHECK(worst < 1e-14);
  CHECK(elliptic_K(0.0) == Approx(pi / 2).epsilon(1e-16));
}

TEST_CASE("K near k = 1 follows ln(4/k') + (k'^2/4)(ln(4/k') - 1) (Abramowitz & Stegun 17.3.26)") {
  for (double kp : {1e-4, 1e-8, 1e-30, 1e-300}) {
    const double L = std::log(4.0 / kp);
    const double series = L + 0.25 * kp * kp * (L - 1.0);
    CHECK(elliptic_K_from_complement(kp) == Approx(series).epsilon(1e-14));
  }
  CHECK(std::isinf(elliptic_K_from_complement(0.0)));
}
