// The report's table of the paper's claims (reports/paper_claims.hpp): each row states a number
// that could be false, and a wrong bound or a wrong pool would show in the words.
#include <catch2/catch.hpp>

#include "roughsphere/reports/paper_claims.hpp"

using namespace roughsphere;
using namespace roughsphere::reports;
using Catch::Contains;

namespace {
Comparison pooled(double rms, Quantity q, bool synthetic) {
  Comparison c;
  c.set = pooled_name(synthetic);
  c.model = "compact";
  c.quantity = q;
  c.synthetic = synthetic;
  c.stats.points = 40;
  c.stats.rms_rel = rms;
  return c;
}
}  // namespace

TEST_CASE("the Eq. 20 claim: 4.75 % at P0' = 0.911, above the paper's 4.6 % on one interval") {
  const PaperClaim c = eq20_claim(CorrelationCoefficients{});
  // docs/equations.md sec. 4 (and test_bulk_deformation): 4.752 % at P0' = 0.911 with the
  // paper's coefficients; the paper says about 4.6 %.
  CHECK_THAT(c.measured, Contains("4.75 %") && Contains("0.911"));
  CHECK_THAT(c.fails, Contains("P0' in 0.89") && Contains("(above 4.6 %)"));
  CHECK_THAT(c.holds, Contains("0.01.."));
  // With Eq. 20 exactly fitted to the quadrature there would be no failing interval: a 1 %
  // change of the exponent moves the maximum (the number in the row changes).
  CorrelationCoefficients other;
  other.eq20[2] = 3.10;
  CHECK_FALSE(eq20_claim(other).measured == c.measured);
}

TEST_CASE("the data claims: compact RMS against the paper's 6.2 % and 7.7 %, each pool apart and labelled") {
  // 5 % radius on measured data is within 6.2 %; 8 % compliance on synthetic data exceeds 7.7 %.
  const std::vector<Comparison> rows{pooled(0.05, Quantity::contact_radius, false),
                                     pooled(0.08, Quantity::compliance, true)};
  const auto claims = data_claims(rows);
  REQUIRE(claims.size() == 2);
  CHECK_THAT(claims[0].claim, Contains("contact-radius") && Contains("6.20 %"));
  CHECK_THAT(claims[0].measured, Contains("5.00 %") && Contains("measured") && Contains("all-measured"));
  CHECK_THAT(claims[0].holds, Contains("measured sets"));
  CHECK(claims[0].fails == "nowhere measured");
  CHECK_THAT(claims[1].claim, Contains("compliance") && Contains("7.70 %"));
  CHECK_THAT(claims[1].measured, Contains("8.00 %") && Contains("synthetic"));
  CHECK(claims[1].holds == "nowhere measured");
  // Only the compact model's pooled rows are claims of the paper.
  Comparison full = pooled(0.01, Quantity::contact_radius, false);
  full.model = "full";
  CHECK(data_claims({full}).empty());
}
