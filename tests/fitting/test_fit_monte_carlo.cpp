// Points from known (non-paper) coefficients plus seeded Gaussian noise (Box-Muller on
// std::mt19937_64, portable). Over 200 independent noise draws:
//  - the fit recovers the true coefficients within three reported standard errors (each draw of
//    the first seed; >= 98 % of all draws, where a Gaussian estimate gives 99.7 %);
//  - the reported standard error agrees with the actual spread of the estimates: the ratio
//    (sample standard deviation over draws) / (mean reported standard error) lies in [0.8, 1.25].
//    With 200 draws the sample standard deviation itself scatters by about 1/sqrt(400) = 5 %, so
//    this band is about four of its standard deviations wide, yet it excludes a standard error
//    that is off by the factor sqrt(2) of a chi-square scaling mistake;
//  - with the true uncertainty given per point, the reduced chi-square averages 1 (within 7 %,
//    about 4 standard deviations of the mean of 200 chi-square/dof values with 40-50 dof).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <vector>

#include "fit_test_support.hpp"
#include "roughsphere/fitting/fit.hpp"

using namespace roughsphere;
using namespace roughsphere::fitting;
using roughsphere::test::coefficient;

namespace {

constexpr int draws = 200;

struct Tally {
  std::vector<std::vector<double>> value, se;
  std::vector<double> reduced_chi_square;
};

Tally monte_carlo(const CorrelationCoefficients& truth, SyntheticOptions grid, FitOptions options,
                  const std::vector<std::string>& names, std::uint64_t seed0) {
  Tally t;
  t.value.resize(names.size());
  t.se.resize(names.size());
  for (int d = 0; d < draws; ++d) {
    grid.seed = seed0 + static_cast<std::uint64_t>(d);
    const FitReport rep = fit_correlations(synthetic_points(truth, grid), options);
    const FitResult& r = rep.fits.at(0);
    REQUIRE(r.report.usable());
    REQUIRE(r.covariance_available);
    for (size_t k = 0; k < names.size(); ++k) {
      t.value[k].push_back(coefficient(r, names[k]).value);
      t.se[k].push_back(*coefficient(r, names[k]).standard_error);
    }
    t.reduced_chi_square.push_back(r.reduced_chi_square);
  }
  return t;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double sample_sd(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

void check_tally(const char* label, const Tally& t, const std::vector<std::string>& names,
                 const std::vector<double>& truth) {
  for (size_t k = 0; k < names.size(); ++k) {
    const double ratio = sample_sd(t.value[k]) / mean(t.se[k]);
    int within = 0;
    for (int d = 0; d < draws; ++d)
      within += std::abs(t.value[k][d] - truth[k]) < 3.0 * t.se[k][d] ? 1 : 0;
    std::printf("monte carlo %-28s %-8s true %-8.4g mean %-10.6g sd %-9.3g mean se %-9.3g "
                "sd/se %.3f  within 3 se %d/%d\n",
                label, names[k].c_str(), truth[k], mean(t.value[k]), sample_sd(t.value[k]),
                mean(t.se[k]), ratio, within, draws);
    INFO(label << " " << names[k] << ": sd/se = " << ratio << ", within 3 se: " << within);
    CHECK(std::abs(t.value[k][0] - truth[k]) < 3.0 * t.se[k][0]);
    CHECK(within >= static_cast<int>(0.98 * draws));
    CHECK(ratio > 0.8);
    CHECK(ratio < 1.25);
  }
}

}  // namespace

TEST_CASE("Monte Carlo: Eq. 17, 2 % noise on P0', unweighted") {
  CorrelationCoefficients truth;
  truth.eq17[0] = 1.2, truth.eq17[1] = 0.1;
  SyntheticOptions g = test::paper_range_grid(10, 5);
  g.a_L_ratio = g.omega_b_edge_ratio = g.kappa_ratio = false;
  g.rel_noise = 0.02;
  FitOptions o;
  o.correlation = CorrelationKind::eq17;  // starts at the paper's 1.37, 0.075
  const std::vector<std::string> names = {"eq17[0]", "eq17[1]"};
  const Tally t = monte_carlo(truth, g, o, names, 1000);
  check_tally("Eq. 17 (unweighted)", t, names, {1.2, 0.1});
  // Unweighted: the reduced chi-square estimates the noise variance, (2 %)^2.
  CHECK(mean(t.reduced_chi_square) == Approx(0.02 * 0.02).epsilon(0.07));
}

TEST_CASE("Monte Carlo: Eq. 18, 1 % noise on a_L', weighted by the given uncertainty") {
  const CorrelationCoefficients truth;  // the paper's
  SyntheticOptions g = test::paper_range_grid(12, 4);
  g.omega_b_edge_ratio = g.kappa_ratio = false;
  g.rel_noise = 0.01;
  g.noise_on_P0 = false;  // P0' is the error-free abscissa of Eq. 18
  g.record_uncertainty = true;
  FitOptions o;
  o.correlation = CorrelationKind::eq18;
  o.start.eq18[0] = 1.5, o.start.eq18[1] = 3.3, o.start.eq18[2] = 2.3;
  const std::vector<std::string> names = {"eq18[0]", "eq18[1]", "eq18[2]"};
  const Tally t = monte_carlo(truth, g, o, names, 2000);
  check_tally("Eq. 18 (weighted)", t, names, {1.605, 3.51, 2.51});
  CHECK(mean(t.reduced_chi_square) == Approx(1.0).epsilon(0.07));
}

TEST_CASE("Monte Carlo: Eq. 20, 1 % noise on the edge deformation, weighted") {
  CorrelationCoefficients truth;
  truth.eq20[0] = 4.6, truth.eq20[1] = 3.0, truth.eq20[2] = 3.3;
  SyntheticOptions g = test::paper_range_grid(12, 4);
  g.a_L_ratio = g.kappa_ratio = false;
  g.rel_noise = 0.01;
  g.noise_on_P0 = false;
  g.record_uncertainty = true;
  FitOptions o;
  o.correlation = CorrelationKind::eq20;
  const std::vector<std::string> names = {"eq20[0]", "eq20[1]", "eq20[2]"};
  const Tally t = monte_carlo(truth, g, o, names, 3000);
  check_tally("Eq. 20 (weighted)", t, names, {4.6, 3.0, 3.3});
  CHECK(mean(t.reduced_chi_square) == Approx(1.0).epsilon(0.07));
}

TEST_CASE("Monte Carlo: measurement-like sets, a_L' and kappa' only, through the chain") {
  // No P0': Eqs. 17 and 18 are reached through a_L' = Eq. 18(Eq. 17(alpha, tau)) and kappa' =
  // Eq. 24 of both (Eq. 20 held at its true value). 2 % noise on both quantities, weighted.
  const CorrelationCoefficients truth;
  SyntheticOptions g = test::paper_range_grid(12, 4);
  g.P0_ratio = g.omega_b_edge_ratio = false;
  g.rel_noise = 0.02;
  g.record_uncertainty = true;
  FitOptions o;
  o.correlation = CorrelationKind::all;
  const std::vector<std::string> names = {"eq17[0]", "eq17[1]", "eq18[0]", "eq18[1]", "eq18[2]"};
  const Tally t = monte_carlo(truth, g, o, names, 4000);
  check_tally("chain 17 -> 18 -> 24 (weighted)", t, names, {1.37, 0.075, 1.605, 3.51, 2.51});
  CHECK(mean(t.reduced_chi_square) == Approx(1.0).epsilon(0.07));
}

TEST_CASE("robust loss: one gross outlier moves least squares, Huber and Cauchy much less") {
  CorrelationCoefficients truth;
  truth.eq17[0] = 1.2, truth.eq17[1] = 0.1;
  SyntheticOptions g = test::paper_range_grid(10, 5);
  g.a_L_ratio = g.omega_b_edge_ratio = g.kappa_ratio = false;
  g.rel_noise = 0.01;
  g.seed = 77;
  const FitTable clean = synthetic_points(truth, g);
  FitOptions o;
  o.correlation = CorrelationKind::eq17;
  const double c_clean = coefficient(fit_correlations(clean, o).fits.at(0), "eq17[0]").value;
  // A gross outlier (observed at 40 % of its value) where P0' is most sensitive to eq17[0]
  // (alpha = 0.8, P0' about 0.5).
  FitTable table = clean;
  const int bad = 5 * 6 + 2;
  REQUIRE(*table.points[bad].P0_ratio > 0.3);
  REQUIRE(*table.points[bad].P0_ratio < 0.7);
  table.points[bad].P0_ratio = *table.points[bad].P0_ratio * 0.4;
  for (LossKind loss : {LossKind::huber, LossKind::cauchy}) {
    o.loss = loss;
    const FitResult r = fit_correlations(table, o).fits.at(0);
    REQUIRE(r.report.usable());
    REQUIRE(r.robust);
    INFO(to_string(loss) << ": clean " << c_clean << ", least squares " << r.robust->least_squares[0]
                         << ", robust " << coefficient(r, "eq17[0]").value);
    const double ls_pull = std::abs(r.robust->least_squares[0] - c_clean);
    CHECK(ls_pull > 3.0 * *coefficient(fit_correlations(clean, FitOptions{}).fits.at(0), "eq17[0]")
                              .standard_error);  // the outlier matters to least squares
    CHECK(std::abs(coefficient(r, "eq17[0]").value - c_clean) < 0.25 * ls_pull);
    CHECK(r.robust->outliers >= 1);
    // The report points at the outlier as the worst case, before and after.
    CHECK(r.quantities.at(0).worst_point_before == bad);
    CHECK(r.quantities.at(0).worst_point_after == bad);
    CHECK(*r.quantities.at(0).worst_after.alpha == *table.points[bad].alpha);
    CHECK(r.robust->scale_from_mad);
    // The effect is reported in units of the least-squares standard error (which the outlier
    // inflates, so the shift in those units stays small).
    CHECK(*r.robust->shift_in_standard_errors[0] ==
          Approx((coefficient(r, "eq17[0]").value - r.robust->least_squares[0]) /
                 *r.robust->least_squares_standard_error[0]));
  }
}

TEST_CASE("robust loss scale: k x 1.4826 MAD with Huber's k = 1.345 and Cauchy's k = 2.385") {
  // The published 95 %-efficiency tuning constants (Holland & Welsch 1977 for Huber's 1.345;
  // 2.385 for the Cauchy loss): with the same least-squares start, both losses take their scale
  // from the same MAD, so the ratio of the two scales is exactly 1.345 / 2.385.
  CorrelationCoefficients truth;
  SyntheticOptions g = test::paper_range_grid(10, 5);
  g.a_L_ratio = g.omega_b_edge_ratio = g.kappa_ratio = false;
  g.rel_noise = 0.01;
  g.seed = 78;
  const FitTable table = synthetic_points(truth, g);
  FitOptions o;
  o.correlation = CorrelationKind::eq17;
  double scale[2] = {0.0, 0.0};
  int k = 0;
  for (LossKind loss : {LossKind::huber, LossKind::cauchy}) {
    o.loss = loss;
    const FitResult r = fit_correlations(table, o).fits.at(0);
    REQUIRE(r.robust);
    REQUIRE(r.robust->scale_from_mad);
    scale[k++] = r.robust->scale;
  }
  CHECK(scale[0] / scale[1] == Approx(1.345 / 2.385).epsilon(1e-12));
  // And the MAD scale is of the 1 % noise: 1.4826 MAD estimates the residuals' sd (0.01 here).
  CHECK(scale[0] / 1.345 == Approx(0.01).epsilon(0.35));
}
