#include "roughsphere/reports/paper_claims.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "roughsphere/model/bulk_deformation.hpp"
#include "roughsphere/model/compact.hpp"
#include "roughsphere/model/extended.hpp"
#include "roughsphere/model/invalid_input.hpp"
#include "roughsphere/reports/gates.hpp"

namespace roughsphere::reports {
namespace {

std::string percent(double x) { return fmt::format("{:.2f} %", 100.0 * x); }

/// Where along an ascending scan a predicate holds, as "a..b" pieces ("" when nowhere).
std::string ranges_where(const std::vector<double>& x, const std::vector<bool>& inside) {
  std::string out;
  for (std::size_t i = 0; i < x.size();) {
    if (!inside[i]) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < x.size() && inside[j + 1]) ++j;
    out += (out.empty() ? "" : ", ") + fmt::format("{:.3g}..{:.3g}", x[i], x[j]);
    i = j + 1;
  }
  return out;
}

struct Tally {
  std::size_t cases = 0, within = 0;
  double worst = 0.0;
  std::string worst_at;
  void add(double error, const std::string& where) {
    ++cases;
    within += error <= paper_correlation_bound ? 1 : 0;
    if (error > worst) worst = error, worst_at = where;
  }
  std::string fraction() const {
    return cases ? fmt::format("{} of {} ({:.1f} %)", within, cases, 100.0 * within / cases) : "no case";
  }
};

}  // namespace

PaperClaim eq20_claim(const CorrelationCoefficients& c) {
  // Eq. 20 is the paper's fit of the edge bulk deformation of Eq. 19 at xi = 1, along the profile
  // exponent gamma of Eq. 13 with a_L' from Eq. 18 (docs/equations.md sec. 4).
  std::vector<double> p0, diff;
  double worst = 0.0, worst_p = 0.0;
  for (int i = 0; i <= 400; ++i) {
    const double p = 0.01 + (1.0 - 0.01) * i / 400.0;
    const double a = correlation::a_L_ratio_eq18(p, c.eq18, c.eq18_branch_point);
    const double quadrature = bulk_deformation_ratio_eq19(1.0, correlation::gamma_eq13(p, a)).value;
    const double d = std::abs(1.0 / correlation::edge_denominator_eq20(p, c.eq20) / quadrature - 1.0);
    p0.push_back(p);
    diff.push_back(d);
    if (d > worst) worst = d, worst_p = p;
  }
  std::vector<bool> holds(diff.size()), fails(diff.size());
  for (std::size_t i = 0; i < diff.size(); ++i) holds[i] = diff[i] <= paper_eq20_bound, fails[i] = !holds[i];
  const std::string where_fails = ranges_where(p0, fails);
  return {"Eq. 20 gives Eq. 19's edge bulk deformation within about 4.6 % (0.01 <= P0' <= 1)",
          fmt::format("largest difference {} at P0' = {:.3f} (401 points along Eqs. 13 and 18)", percent(worst), worst_p),
          "P0' in " + ranges_where(p0, holds),
          where_fails.empty() ? std::string("nowhere measured") : "P0' in " + where_fails + " (above 4.6 %)"};
}

std::vector<PaperClaim> sweep_claims(const datasets::SweepTable& sweep, const CorrelationCoefficients& coefficients) {
  const auto& col = [&](const char* n) -> const std::vector<double>& { return sweep.column(n).values; };
  const auto &alpha = col("alpha"), &tau = col("tau"), &c2 = col("c2"), &c1 = col("c1_over_Eprime");
  const auto &rho = col("rho"), &Ep = col("Eprime"), &sigma = col("sigma"), &slope = col("slope"), &load = col("load");
  const auto &P0 = col("P0_ratio"), &aL = col("a_L_ratio");
  CompactOptions compact;
  compact.coefficients = coefficients;
  Tally compact_P0, compact_aL, extended_P0, extended_aL;
  // Where Eqs. 17-18 hold: both P0' and a_L' within 4.5 %, counted at alpha <= 0.1 and above.
  Tally near_hertz, rough;
  // The full model's P0' at each (alpha, tau, c2) node across the sweep's c1/E' values.
  std::map<std::tuple<double, double, double>, std::pair<double, double>> spread;
  for (std::size_t i = 0; i < sweep.rows(); ++i) {
    if (sweep.status[i] != "converged") continue;
    auto& [lo, hi] = spread.try_emplace({alpha[i], tau[i], c2[i]}, 1e300, 0.0).first->second;
    lo = std::min(lo, P0[i]);
    hi = std::max(hi, P0[i]);
    if (!(P0[i] >= 0.01 && P0[i] <= 1.0)) continue;  // the paper's range of Eqs. 17-18
    const std::string where =
        fmt::format("alpha {:.3g}, tau {:.3g}, c2 {:.3g}, c1/E' {:.3g}", alpha[i], tau[i], c2[i], c1[i]);
    const ContactParameters contact{rho[i], Ep[i], sigma[i], slope[i], load[i]};
    try {
      const CompactResult r = compact_model(contact, compact);
      if (r.report.usable()) {
        compact_P0.add(std::abs(r.P0_ratio / P0[i] - 1.0), where);
        compact_aL.add(std::abs(r.a_L_ratio / aL[i] - 1.0), where);
        const double both = std::max(std::abs(r.P0_ratio / P0[i] - 1.0), std::abs(r.a_L_ratio / aL[i] - 1.0));
        (alpha[i] <= 0.1 ? near_hertz : rough).add(both, where);
      }
    } catch (const InvalidInput&) {
    }
    try {
      const ExtendedResult r = extended_model(contact, MicrohardnessParameters{c1[i] * Ep[i], c2[i]});
      if (r.report.usable()) {
        extended_P0.add(std::abs(r.P0_ratio / P0[i] - 1.0), where);
        extended_aL.add(std::abs(r.a_L_ratio / aL[i] - 1.0), where);
      }
    } catch (const InvalidInput&) {
    }
  }
  std::vector<PaperClaim> claims;
  claims.push_back({"Eqs. 17-18 follow the full model within 4.5 % for 0.01 <= P0' <= 1",
                    fmt::format("within 4.5 %: P0' {}, a_L' {} of the sweep's converged cases", compact_P0.fraction(),
                                compact_aL.fraction()),
                    fmt::format("both within 4.5 % at alpha <= 0.1: {}; at alpha > 0.1: {} (envelope maps below)",
                                near_hertz.fraction(), rough.fraction()),
                    fmt::format("largest P0' error {} at {}; largest a_L' error {} at {}", percent(compact_P0.worst),
                                compact_P0.worst_at, percent(compact_aL.worst), compact_aL.worst_at)});
  claims.push_back({"(this project) the extended model, fitted to the full model, on the same cases",
                    fmt::format("within 4.5 %: P0' {}, a_L' {}", extended_P0.fraction(), extended_aL.fraction()),
                    "the fitted envelope alpha 1e-3..100, tau 20..1e4, c2 -0.5..0 (docs/extended-model.md)",
                    fmt::format("largest P0' error {} at {}; largest a_L' error {} at {}", percent(extended_P0.worst),
                                extended_P0.worst_at, percent(extended_aL.worst), extended_aL.worst_at)});
  std::size_t nodes = 0, small = 0, near_nodes = 0, near_small = 0;
  double worst = 0.0;
  std::string worst_at;
  for (const auto& [node, range] : spread) {
    if (range.first <= 0.0 || range.second == range.first) continue;  // one c1/E' only: no spread
    ++nodes;
    const double s = range.second / range.first - 1.0;
    small += s <= paper_correlation_bound ? 1 : 0;
    if (std::get<0>(node) <= 0.1) near_nodes += 1, near_small += s <= paper_correlation_bound ? 1 : 0;
    if (s > worst)
      worst = s, worst_at = fmt::format("alpha {:.3g}, tau {:.3g}, c2 {:.3g}", std::get<0>(node), std::get<1>(node),
                                        std::get<2>(node));
  }
  claims.push_back({"E'/H_mic has little effect on P0' (Eq. 17 carries none)",
                    fmt::format("spread max/min - 1 of the full model's P0' over the sweep's c1/E' values: within "
                                "4.5 % at {} of {} (alpha, tau, c2) nodes",
                                small, nodes),
                    fmt::format("at alpha <= 0.1: {} of {} nodes within 4.5 %; above: {} of {}", near_small, near_nodes,
                                small - near_small, nodes - near_nodes),
                    fmt::format("largest spread {} at {}", percent(worst), worst_at)});
  return claims;
}

std::vector<PaperClaim> data_claims(const std::vector<Comparison>& comparisons) {
  std::vector<PaperClaim> claims;
  for (Quantity q : {Quantity::contact_radius, Quantity::compliance}) {
    const bool radius = q == Quantity::contact_radius;
    const double paper = radius ? paper_rms_contact_radius : paper_rms_compliance;  // against its data
    for (const char* pool_name : {pooled_measured, pooled_synthetic}) {
      const auto it = std::find_if(comparisons.begin(), comparisons.end(), [&](const Comparison& c) {
        return c.set == pool_name && c.model == "compact" && c.quantity == q;
      });
      if (it == comparisons.end() || it->stats.points == 0) continue;
      const bool within = it->stats.rms_rel <= paper;
      const std::string kind = it->synthetic ? "synthetic" : "measured";
      claims.push_back(
          {fmt::format("the compact model's RMS difference from the {} data is {}", radius ? "contact-radius" : "compliance",
                       percent(paper)),
           fmt::format("RMS {} over {} {} points ({})", percent(it->stats.rms_rel), it->stats.points, kind, pool_name),
           within ? "on these " + kind + " sets, pooled" : std::string("nowhere measured"),
           within ? std::string("nowhere measured") : "on these " + kind + " sets, pooled (per set: the table above)"});
    }
  }
  return claims;
}

}  // namespace roughsphere::reports
