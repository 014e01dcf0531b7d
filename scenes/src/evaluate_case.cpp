#include "roughsphere/scenes/evaluate_case.hpp"

#include "roughsphere/model/compact.hpp"
#include "roughsphere/model/constants.hpp"
#include "roughsphere/model/extended.hpp"
#include "roughsphere/model/full_model.hpp"
#include "roughsphere/model/hertz.hpp"
#include "roughsphere/model/invalid_input.hpp"

namespace roughsphere::scenes {

EnvelopePoint envelope_point(const ContactParameters& c, const MicrohardnessParameters& hardness) {
  const HertzResult h = hertz_unchecked(c.rho_m, c.Eprime_Pa, c.load_N);
  const DimensionlessGroups g = groups_of(c, h);
  const double hr = c.sigma_m > 0.0 ? effective_hardness_ratio(hardness.c1_Pa, hardness.c2, c.sigma_m, c.slope, c.Eprime_Pa)
                                    : hardness.c1_Pa / c.Eprime_Pa;
  return {g.alpha, g.tau, hardness.c2, hr};
}

namespace {

/// Total real contact area over the grid divided by the apparent area pi a_L^2 (trapezoid rule
/// on the nodes, 2 pi r A_r/A_a dr).
// The real contact area over the apparent area pi a_L^2. The ratio profile is piecewise linear
// between nodes, as the solver's pressure is, so int 2 pi r f(r) dr is integrated exactly on each
// panel [a, b]: (b - a)/6 (a (2 f_a + f_b) + b (f_a + 2 f_b)), the rule the solver's load uses.
// (The trapezoidal rule on r f(r) was 0.2 % off F / (H_mic pi a_L^2) on an 18-node grid.)
double real_area_fraction(const RadialProfiles& p, double a_L_m) {
  double area = 0.0;
  for (std::size_t i = 1; i < p.r_m.size(); ++i) {
    const double a = p.r_m[i - 1], b = p.r_m[i];
    const double fa = p.real_area_ratio[i - 1], fb = p.real_area_ratio[i];
    area += (b - a) / 6.0 * (a * (2 * fa + fb) + b * (fa + 2 * fb));
  }
  return 2 * pi * area / (pi * a_L_m * a_L_m);
}

}  // namespace

CaseAnswer evaluate_case(const SceneContact& sc, std::size_t index, double load_N, const Selection& sel) {
  CaseAnswer a;
  a.contact_index = index;
  a.contact_name = sc.name;
  a.load_N = load_N;
  a.tolerance = sc.tolerance;
  a.selection = sel;
  ContactParameters c = sc.contact;
  c.load_N = load_N;
  const EnvelopePoint p = envelope_point(c, sc.hardness);
  a.groups = {p.alpha, p.tau};
  a.h = p.h;
  const OutputSet& want = sc.outputs;
  auto put = [&](Output o, std::optional<double>& slot, double v) {
    if (want.has(o)) slot = v;
  };
  auto put_closed_form = [&](const CompactResult& r) {
    a.report = r.report;
    put(Output::a_L, a.a_L_m, r.a_L_m);
    put(Output::P0, a.P0_Pa, r.P0_Pa);
    put(Output::gamma, a.gamma, r.gamma);
    put(Output::kappa, a.kappa_m, r.kappa_m);
  };
  try {
    switch (sel.model) {
      case Model::hertz: {
        const HertzResult h = hertz(c);
        ++a.calls.hertz;
        put(Output::a_L, a.a_L_m, h.a_H_m);
        put(Output::P0, a.P0_Pa, h.P0_H_Pa);
        put(Output::gamma, a.gamma, 0.5);  // Eq. 12 with gamma = 1/2 is Eq. 2
        put(Output::kappa, a.kappa_m, h.kappa_H_m);
        break;
      }
      case Model::compact:
        ++a.calls.compact;
        put_closed_form(compact_model(c));
        break;
      case Model::extended:  // an ExtendedResult is a CompactResult with h and H' beside
        ++a.calls.extended;
        put_closed_form(extended_model(c, sc.hardness));
        break;
      case Model::full: {
        FullModelOptions o;
        o.tolerance = full_model_tolerance(sc.tolerance);
        o.profiles = want.needs_profiles();  // the only switch that makes profiles exist
        const FullModelResult r = solve_plastic(c, sc.hardness, o);
        ++a.calls.full;
        a.calls.full_profiles = o.profiles;
        a.report = r.report;
        if (!r.report.usable()) break;  // no numbers from a result that cannot be used
        put(Output::a_L, a.a_L_m, r.a_L_m);
        put(Output::P0, a.P0_Pa, r.P0_Pa);
        put(Output::gamma, a.gamma, r.gamma);
        put(Output::kappa, a.kappa_m, r.kappa_m);
        if (want.has(Output::pressure_profile)) a.pressure_Pa = RadialProfile{r.profiles.r_m, r.profiles.P_Pa};
        if (want.has(Output::bulk_deformation_profile))
          a.omega_b_m = RadialProfile{r.profiles.r_m, r.profiles.omega_b_m};
        if (want.has(Output::real_area_fraction)) {
          a.real_area_ratio = RadialProfile{r.profiles.r_m, r.profiles.real_area_ratio};
          a.real_area_fraction = real_area_fraction(r.profiles, r.a_L_m);
        }
        break;
      }
    }
  } catch (const InvalidInput& e) {
    a.report.status = Status::outside_validity;
    a.report.message = e.what();
  }
  if (!a.report.usable()) {
    a.a_L_m.reset();
    a.P0_Pa.reset();
    a.gamma.reset();
    a.kappa_m.reset();
  }
  return a;
}

}  // namespace roughsphere::scenes
