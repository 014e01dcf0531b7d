// Degenerate input gives an InvalidInput whose message names the offending value.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "fit_test_support.hpp"
#include "roughsphere/fitting/fit.hpp"
#include "roughsphere/model/invalid_input.hpp"

using namespace roughsphere;
using namespace roughsphere::fitting;
using Catch::Matchers::Contains;

namespace {
FitTable p0_table(int n_alpha, int n_tau) {
  SyntheticOptions g = test::paper_range_grid(n_alpha, n_tau);
  g.a_L_ratio = g.omega_b_edge_ratio = g.kappa_ratio = false;
  return synthetic_points(CorrelationCoefficients{}, g);
}
FitOptions eq17() {
  FitOptions o;
  o.correlation = CorrelationKind::eq17;
  return o;
}
}  // namespace

TEST_CASE("too few points") {
  FitTable t = p0_table(2, 1);
  t.points[1].tau = 20.0;  // two distinct alpha and tau, but m = 2 = n
  CHECK_THROWS_WITH(fit_correlations(t, eq17()), Contains("m = 2") && Contains("n = 2"));
  CHECK_THROWS_AS(fit_correlations(FitTable{}, eq17()), InvalidInput);
}

TEST_CASE("all points at one alpha, or at one tau") {
  CHECK_THROWS_WITH(fit_correlations(p0_table(1, 5), eq17()),
                    Contains("alpha = 0.001") && Contains("two distinct alpha"));
  CHECK_THROWS_WITH(fit_correlations(p0_table(6, 1), eq17()),
                    Contains("tau = 10") && Contains("two distinct tau"));
}

TEST_CASE("NaN and out-of-range values name the point and the quantity") {
  FitTable t = p0_table(6, 3);
  t.points[3].alpha = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(fit_correlations(t, eq17()), Contains("points[3].alpha = nan"));
  t = p0_table(6, 3);
  t.points[4].P0_ratio = -0.2;
  CHECK_THROWS_WITH(fit_correlations(t, eq17()), Contains("points[4].P0_ratio = -0.2"));
  t = p0_table(6, 3);
  t.points[5].rel_uncertainty = 0.0;
  CHECK_THROWS_WITH(fit_correlations(t, eq17()), Contains("points[5].rel_uncertainty = 0"));
}

TEST_CASE("uncertainty given for only some points") {
  FitTable t = p0_table(6, 3);
  t.points[0].rel_uncertainty = 0.02;
  CHECK_THROWS_WITH(fit_correlations(t, eq17()), Contains("given for 1 of 18 points"));
}

TEST_CASE("Eq. 18 with an empty branch, Eq. 20 with too few distinct P0'") {
  SyntheticOptions g = test::paper_range_grid();
  g.alpha = {1e-3, 1e-2, 0.05, 0.1};  // P0' > 0.47 everywhere: no lower-branch point
  g.omega_b_edge_ratio = g.kappa_ratio = false;
  FitOptions o;
  o.correlation = CorrelationKind::eq18;
  CHECK_THROWS_WITH(fit_correlations(synthetic_points(CorrelationCoefficients{}, g), o),
                    Contains("below the branch point 0.47"));
  o.eq18_continuous = true;  // the continuous form needs no lower-branch point
  CHECK(fit_correlations(synthetic_points(CorrelationCoefficients{}, g), o).fits.at(0).report.usable());

  FitTable t;
  for (int i = 0; i < 6; ++i) {
    FitPoint p;
    p.P0_ratio = i < 3 ? 0.2 : 0.8;
    p.omega_b_edge_ratio = 0.3 + 0.01 * i;
    t.points.push_back(p);
  }
  o.correlation = CorrelationKind::eq20;
  CHECK_THROWS_WITH(fit_correlations(t, o), Contains("2 distinct P0'"));
}

TEST_CASE("a residual that needs alpha and tau on a point without them") {
  FitTable t;
  for (int i = 0; i < 5; ++i) {
    FitPoint p;
    p.a_L_ratio = 1.0 + 0.1 * i;  // no P0', no alpha: Eq. 18 cannot be reached
    t.points.push_back(p);
  }
  FitOptions o;
  o.correlation = CorrelationKind::eq18;
  CHECK_THROWS_WITH(fit_correlations(t, o), Contains("points[0].alpha is missing"));
}

TEST_CASE("unknown names and a bad quadrature sweep") {
  CHECK_THROWS_WITH(parse_correlation_kind("eq19"), Contains("'eq19'"));
  CHECK_THROWS_WITH(parse_loss_kind("l1"), Contains("'l1'"));
  QuadratureSweep s;
  s.points = 1;
  CHECK_THROWS_WITH(quadrature_edge_points(CorrelationCoefficients{}, s),
                    Contains("quadrature.points = 1"));
}

TEST_CASE("a rank-deficient Jacobian is reported, not hidden") {
  // P0' ~ 1e-7: the Eq. 20 term c1 P0'^c2 is ~1e-21, so c1 and c2 are numerically undetermined
  // (the checks on distinct values pass; only the covariance can tell).
  FitTable t;
  for (int i = 1; i <= 6; ++i) {
    FitPoint p;
    p.P0_ratio = 1e-7 * i;
    p.omega_b_edge_ratio = 0.2 + 0.01 * i;
    t.points.push_back(p);
  }
  FitOptions o;
  o.correlation = CorrelationKind::eq20;
  const FitReport rep = fit_correlations(t, o);
  const FitResult& r = rep.fits.at(0);
  CHECK_FALSE(r.covariance_available);
  CHECK_THAT(r.covariance_message, Contains("rank-deficient"));
  CHECK_FALSE(r.coefficients.at(0).standard_error.has_value());
  CHECK_FALSE(rep.usable());
}
