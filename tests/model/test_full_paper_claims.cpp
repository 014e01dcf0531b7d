// The paper's claims about its compact model, measured against the full model (equations.md
// sec. 6). These tests PRINT what they find; they assert only physics that must hold whatever
// the paper says (monotone trends, orderings), never the paper's accuracy claims.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "full_test_cases.hpp"
#include "roughsphere/model/correlations.hpp"
#include "roughsphere/model/full_model.hpp"
#include "roughsphere/model/sweep.hpp"

using namespace roughsphere;

namespace {
double logspace(double lo, double hi, int i, int n) {
  return lo * std::pow(hi / lo, static_cast<double>(i) / (n - 1));
}
}  // namespace

TEST_CASE("Eqs. 17-18 against the full model across alpha, tau, c2 and c1/E'",
          "[full][paper]") {
  SweepGrid g;
  for (int i = 0; i < 26; ++i) g.alpha.push_back(logspace(1e-3, 1e2, i, 26));
  g.tau = {10, 30, 100, 300, 1000, 1e4};
  g.c2 = {-0.35, -0.23, -0.1, 0.0};
  g.c1_over_Eprime = {0.01, 0.03, 0.1};
  SweepOptions o;  // rho 25 mm, E' 112 GPa frame
  const auto records = run_sweep(sweep_cases(g), o);
  const CorrelationCoefficients cc;

  struct Worst {
    double err = 0.0;
    SweepCase at{};
    double full = 0.0, compact = 0.0;
  } worst_P, worst_a;
  int in_range = 0, within_P = 0, within_a = 0, converged = 0;
  // The same, only where lambda >= 0 everywhere (A_r/A_a <= 1/2: the asperities are not crushed
  // into a saturated plastic layer, P < H_mic / 2).
  int light = 0, light_P = 0, light_a = 0;
  Worst light_worst_P, light_worst_a;
  std::vector<double> bin_P(5, 0.0), bin_a(5, 0.0);  // max error per decade of alpha from 1e-3
  // max errors per (tau, c1/E') cell, over alpha and c2
  std::vector<std::vector<double>> cell_P(g.tau.size(), std::vector<double>(g.c1_over_Eprime.size(), 0.0));
  auto cell_a = cell_P;
  for (const auto& r : records) {
    if (!r.result.report.usable()) continue;
    ++converged;
    const double Pf = r.result.P0_ratio, af = r.result.a_L_ratio;
    CHECK(Pf > 0.0);
    CHECK(Pf < 1.0 + 1e-3);  // roughness never raises the central pressure above Hertz's
    if (Pf < 0.01) continue;  // the range the paper claims: 0.01 <= P0' <= 1
    ++in_range;
    const double Pc = correlation::p0_ratio_eq17(r.result.groups.alpha, r.result.groups.tau, cc.eq17);
    const double ac = correlation::a_L_ratio_eq18(Pc, cc.eq18, cc.eq18_branch_point);
    const double eP = std::abs(Pc / Pf - 1), ea = std::abs(ac / af - 1);
    within_P += eP <= 0.045;
    within_a += ea <= 0.045;
    const int bin = std::clamp(static_cast<int>(std::floor(std::log10(r.inputs.alpha / 1e-3))), 0, 4);
    bin_P[bin] = std::max(bin_P[bin], eP);
    bin_a[bin] = std::max(bin_a[bin], ea);
    const auto it = static_cast<std::size_t>(std::find(g.tau.begin(), g.tau.end(), r.inputs.tau) - g.tau.begin());
    const auto ic = static_cast<std::size_t>(
        std::find(g.c1_over_Eprime.begin(), g.c1_over_Eprime.end(), r.inputs.c1_over_Eprime) -
        g.c1_over_Eprime.begin());
    cell_P[it][ic] = std::max(cell_P[it][ic], eP);
    cell_a[it][ic] = std::max(cell_a[it][ic], ea);
    if (r.result.diagnostics.min_lambda >= 0.0) {
      ++light;
      light_P += eP <= 0.045;
      light_a += ea <= 0.045;
      if (eP > light_worst_P.err) light_worst_P = {eP, r.inputs, Pf, Pc};
      if (ea > light_worst_a.err) light_worst_a = {ea, r.inputs, af, ac};
    }
    if (eP > worst_P.err) worst_P = {eP, r.inputs, Pf, Pc};
    if (ea > worst_a.err) worst_a = {ea, r.inputs, af, ac};
  }
  std::printf("\nCompact (Eqs. 17, 18) vs full model, %zu cases, %d converged, %d with 0.01 <= P0' <= 1:\n",
              records.size(), converged, in_range);
  std::printf("  within 4.5 %%: P0' %d (%.1f %%), a_L' %d (%.1f %%)\n", within_P,
              100.0 * within_P / in_range, within_a, 100.0 * within_a / in_range);
  std::printf("  max |Eq.17/full - 1| = %.3f at alpha %.3g tau %g c2 %g c1/E' %g (full %.4f, Eq. 17 %.4f)\n",
              worst_P.err, worst_P.at.alpha, worst_P.at.tau, worst_P.at.c2, worst_P.at.c1_over_Eprime,
              worst_P.full, worst_P.compact);
  std::printf("  max |Eq.18/full - 1| = %.3f at alpha %.3g tau %g c2 %g c1/E' %g (full %.4f, Eq. 18 %.4f)\n",
              worst_a.err, worst_a.at.alpha, worst_a.at.tau, worst_a.at.c2, worst_a.at.c1_over_Eprime,
              worst_a.full, worst_a.compact);
  std::printf("  max error by alpha decade:   P0'      a_L'\n");
  for (int b = 0; b < 5; ++b)
    std::printf("    alpha in [%6.0e, %6.0e)  %7.3f  %7.3f\n", 1e-3 * std::pow(10.0, b),
                1e-3 * std::pow(10.0, b + 1), bin_P[b], bin_a[b]);
  std::printf("  where lambda >= 0 everywhere (%d cases): within 4.5 %%: P0' %.1f %%, a_L' %.1f %%\n", light,
              100.0 * light_P / std::max(light, 1), 100.0 * light_a / std::max(light, 1));
  std::printf("    max P0' error %.3f at alpha %.3g tau %g c2 %g c1/E' %g (full %.4f, Eq. 17 %.4f)\n",
              light_worst_P.err, light_worst_P.at.alpha, light_worst_P.at.tau, light_worst_P.at.c2,
              light_worst_P.at.c1_over_Eprime, light_worst_P.full, light_worst_P.compact);
  std::printf("    max a_L' error %.3f at alpha %.3g tau %g c2 %g c1/E' %g (full %.4f, Eq. 18 %.4f)\n",
              light_worst_a.err, light_worst_a.at.alpha, light_worst_a.at.tau, light_worst_a.at.c2,
              light_worst_a.at.c1_over_Eprime, light_worst_a.full, light_worst_a.compact);
  std::printf("  max error per tau and c1/E' (P0' | a_L'); P0_H/E' = 2/(pi tau):\n  %8s", "tau");
  for (double c1 : g.c1_over_Eprime) std::printf("   c1/E'=%-12g", c1);
  std::printf("\n");
  for (std::size_t it = 0; it < g.tau.size(); ++it) {
    std::printf("  %8g", g.tau[it]);
    for (std::size_t ic = 0; ic < g.c1_over_Eprime.size(); ++ic)
      std::printf("   %6.3f | %6.3f ", cell_P[it][ic], cell_a[it][ic]);
    std::printf("\n");
  }
  CHECK(in_range > 500);
}

TEST_CASE("effect of E'/H_mic on P0' (constant microhardness)", "[full][paper]") {
  std::printf("\nP0' of the full model against E'/H_mic (c2 = 0, tau = 100):\n  %8s", "E'/H_mic");
  const std::vector<double> ratios = {5, 10, 20, 50, 100, 200, 500};
  const std::vector<double> alphas = {0.03, 0.1, 0.3, 1, 3, 10};
  for (double a : alphas) std::printf("  alpha=%-6g", a);
  std::printf("\n");
  std::vector<double> lo(alphas.size(), 1e9), hi(alphas.size(), 0.0);
  for (double EH : ratios) {
    std::printf("  %8g", EH);
    for (std::size_t k = 0; k < alphas.size(); ++k) {
      const ContactParameters c = test::contact_from_groups(alphas[k], 100, 50);
      const FullModelResult r = solve_plastic(c, MicrohardnessParameters::constant(c.Eprime_Pa / EH));
      if (r.report.usable()) {
        std::printf("  %12.4f", r.P0_ratio);
        lo[k] = std::min(lo[k], r.P0_ratio);
        hi[k] = std::max(hi[k], r.P0_ratio);
      } else {
        std::printf("  %12s", to_string(r.report.status).data());
      }
    }
    std::printf("\n");
  }
  std::printf("  %8s", "spread");
  for (std::size_t k = 0; k < alphas.size(); ++k) std::printf("  %11.1f%%", 100.0 * (hi[k] / lo[k] - 1));
  std::printf("\n  (Eq. 17 has no E'/H_mic dependence.)\n");
  // Physics: a softer surface (larger E'/H_mic) flattens the asperities more, so P0' cannot rise.
  for (std::size_t k = 0; k < alphas.size(); ++k) {
    double previous = 2.0;
    for (double EH : ratios) {
      const ContactParameters c = test::contact_from_groups(alphas[k], 100, 50);
      const FullModelResult r = solve_plastic(c, MicrohardnessParameters::constant(c.Eprime_Pa / EH));
      if (!r.report.usable()) continue;
      CHECK(r.P0_ratio <= previous + 1e-9);
      previous = r.P0_ratio;
    }
  }
}

TEST_CASE("Greenwood-Tripp P0' against alpha for mu = 4 and 17, and Eq. 17 (the paper's Fig. 8)",
          "[full][paper][gt]") {
  const CorrelationCoefficients cc;
  std::printf("\nP0' against alpha: Greenwood-Tripp (full model, elastic asperities) and Eq. 17:\n");
  std::printf("  %8s %10s %10s %12s %12s %12s\n", "alpha", "GT mu=4", "GT mu=17", "Eq17 tau=10",
              "Eq17 tau=100", "Eq17 tau=1e3");
  double prev4 = 2.0, prev17 = 2.0;
  for (int i = 0; i < 13; ++i) {
    const double alpha = logspace(1e-3, 1e2, i, 13);
    const FullModelResult g4 = solve_greenwood_tripp(test::contact_from_alpha(alpha), {4.0});
    const FullModelResult g17 = solve_greenwood_tripp(test::contact_from_alpha(alpha), {17.0});
    REQUIRE(g4.report.usable());
    REQUIRE(g17.report.usable());
    std::printf("  %8.3g %10.4f %10.4f %12.4f %12.4f %12.4f\n", alpha, g4.P0_ratio, g17.P0_ratio,
                correlation::p0_ratio_eq17(alpha, 10.0, cc.eq17),
                correlation::p0_ratio_eq17(alpha, 100.0, cc.eq17),
                correlation::p0_ratio_eq17(alpha, 1000.0, cc.eq17));
    // Physics: P0' falls with roughness; denser/blunter summits (larger mu) make a stiffer
    // rough layer, so a higher P0' at the same alpha.
    CHECK(g4.P0_ratio < prev4);
    CHECK(g17.P0_ratio < prev17);
    CHECK(g17.P0_ratio > g4.P0_ratio);
    prev4 = g4.P0_ratio;
    prev17 = g17.P0_ratio;
  }
}
