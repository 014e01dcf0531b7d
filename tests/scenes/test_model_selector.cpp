// Model selection: the envelope lookup takes the largest measured error over the grid rows that
// bracket a contact (never an interpolation), refuses to bound a contact outside the data, and the
// selector picks Hertz, the compact model or the full model where it should.
#include <catch2/catch.hpp>
#include <cmath>

#include "roughsphere/scenes/model_selector.hpp"
#include "scene_test_support.hpp"

using namespace roughsphere;
using namespace roughsphere::scenes;

namespace {

/// A hand-made envelope: alpha {0.01, 0.1}, tau {10, 100}, c2 {0}, h {0.05, 0.1}; every error is
/// 0.01 except one row, so the lookup's answer is predictable by hand.
ErrorEnvelope toy_envelope(double special_error, int special_row) {
  ErrorEnvelope e;
  e.reference_tolerance = 1e-3;
  int n = 0;
  for (double a : {0.01, 0.1})
    for (double t : {10.0, 100.0})
      for (double h : {0.05, 0.1}) {
        EnvelopeRow r;
        r.alpha = a;
        r.tau = t;
        r.c2 = 0.0;
        r.c1_over_Eprime = h;
        r.h = h;
        r.hertz_error.fill(0.01);
        r.compact_error.fill(0.01);
        if (n++ == special_row) r.compact_error[static_cast<int>(Output::kappa)] = special_error;
        e.rows.push_back(r);
      }
  e.index();
  return e;
}

OutputSet only(Output o) {
  OutputSet s;
  s.add(o);
  return s;
}

}  // namespace

TEST_CASE("the bound is the largest error over the bracketing rows, plus the reference tolerance") {
  // Row 7 is alpha 0.1, tau 100, h 0.1: a corner of every bracket below.
  const ErrorEnvelope e = toy_envelope(0.2, 7);
  const EnvelopePoint inside{0.05, 50.0, 0.0, 0.07};
  CHECK(*e.bound(Model::compact, inside, only(Output::kappa)) == Approx(0.2 + 1e-3));
  // The other outputs of that row were 0.01: asking only for a_L gives 0.011.
  CHECK(*e.bound(Model::compact, inside, only(Output::a_L)) == Approx(0.011));
  CHECK(*e.bound(Model::hertz, inside, only(Output::kappa)) == Approx(0.011));
  // On a node whose brackets do not reach row 7 (h = 0.05 exactly), the 0.2 is not seen.
  CHECK(*e.bound(Model::compact, {0.05, 50.0, 0.0, 0.05}, only(Output::kappa)) == Approx(0.011));
}

TEST_CASE("no bound outside the data or where a bracketing row lacks a measurement") {
  const ErrorEnvelope e = toy_envelope(std::nan(""), 0);
  const OutputSet s = only(Output::a_L);
  CHECK_FALSE(e.bound(Model::compact, {0.2, 50.0, 0.0, 0.07}, s));    // alpha beyond the grid
  CHECK_FALSE(e.bound(Model::compact, {0.05, 5.0, 0.0, 0.07}, s));    // tau below it
  CHECK_FALSE(e.bound(Model::compact, {0.05, 50.0, -0.1, 0.07}, s));  // c2 not covered
  CHECK_FALSE(e.bound(Model::compact, {0.05, 50.0, 0.0, 0.2}, s));    // h above it
  // Row 0 (alpha 0.01, tau 10, h 0.05) has no kappa measurement: contacts next to it get none.
  CHECK_FALSE(e.bound(Model::compact, {0.02, 20.0, 0.0, 0.07}, only(Output::kappa)));
  CHECK(e.bound(Model::compact, {0.02, 20.0, 0.0, 0.07}, only(Output::a_L)));
}

TEST_CASE("the selector picks Hertz, the compact model or the full model where it should (no extended data)") {
  const ErrorEnvelope e = toy_envelope(0.2, 7);
  const OutputSet k = only(Output::kappa);
  // Tolerance 0.05: Hertz's bound 0.011 serves.
  CHECK(select_model(e, {0.05, 50.0, 0.0, 0.07}, k, 0.05, false).model == Model::hertz);
  // Tolerance 0.005: neither cheap model's bound (0.011) is small enough.
  const Selection full = select_model(e, {0.05, 50.0, 0.0, 0.07}, k, 0.005, false);
  CHECK(full.model == Model::full);
  CHECK(*full.error_bound == Approx(1e-3));  // the full model's own grid tolerance
  // A profile needs the full model whatever the bounds.
  CHECK(select_model(e, {0.05, 50.0, 0.0, 0.07}, only(Output::pressure_profile), 0.5, false).model == Model::full);
  // Smooth surfaces: Hertz is exact.
  const Selection smooth = select_model(e, {0.0, 50.0, 0.0, 0.07}, k, 1e-4, true);
  CHECK(smooth.model == Model::hertz);
  CHECK(*smooth.error_bound == 0.0);
  // Forced: the model asked for, with the bound it carries (none outside the data).
  const Selection forced = select_model(e, {5.0, 50.0, 0.0, 0.07}, k, 0.05, false, Model::compact);
  CHECK(forced.model == Model::compact);
  CHECK_FALSE(forced.error_bound);
}

TEST_CASE("the extended model serves between the compact and the full model, where it is measured") {
  // The toy rows measure no extended error (NaN by default): it is never chosen.
  ErrorEnvelope e = toy_envelope(0.2, 7);
  const OutputSet k = only(Output::kappa);
  const EnvelopePoint p{0.05, 50.0, 0.0, 0.07};
  CHECK(select_model(e, p, k, 0.005, false).model == Model::full);
  CHECK_FALSE(e.bound(Model::extended, p, k));
  // Measured at 0.003 everywhere: its bound 0.004 meets 0.005, which the compact model's 0.2 does not.
  for (auto& r : e.rows) r.extended_error.fill(0.003);
  e.index();
  const Selection x = select_model(e, p, k, 0.005, false);
  CHECK(x.model == Model::extended);
  CHECK(*x.error_bound == Approx(0.003 + 1e-3));
  // Hertz (0.011) still comes first where it is good enough.
  CHECK(select_model(e, p, k, 0.05, false).model == Model::hertz);
  // Tighter than every closed form: the full model, naming the best closed form's bound.
  const Selection f = select_model(e, p, k, 0.002, false);
  CHECK(f.model == Model::full);
  CHECK_THAT(f.note, Catch::Contains("extended model's measured bound 0.004"));
}

TEST_CASE("on the shipped envelope: Hertz at the smallest alpha, compact at moderate alpha, extended beyond") {
  const ErrorEnvelope& e = roughsphere::test::shipped_envelope();
  OutputSet s;
  for (Output o : {Output::a_L, Output::P0, Output::kappa}) s.add(o);
  // tau between 1000 and 3000, c2 = 0, h between 0.056 and 0.1 (c1/E' grid of the shipped sweep).
  auto at = [&](double alpha) { return EnvelopePoint{alpha, 1500.0, 0.0, 0.07}; };
  // On those rows of the shipped sweep (worst of a_L, P0, kappa, computed independently from the
  // sweep's columns): alpha 1e-3..1.6e-3, Hertz 0.9 %, compact 0.6 %; alpha 0.04..0.063, Hertz
  // 12 %, compact 2.0 %; alpha 0.4..0.63, compact 19 %.
  CHECK(select_model(e, at(1.2e-3), s, 0.02, false).model == Model::hertz);
  const Selection mid = select_model(e, at(0.05), s, 0.05, false);
  CHECK(mid.model == Model::compact);
  CHECK(*mid.error_bound <= 0.05);
  CHECK(*mid.error_bound > *e.bound(Model::compact, at(1.2e-3), s));
  // alpha 0.4..0.63: compact 19.5 %, the extended model 1.93 % (the bracketing rows of
  // scenes/envelope.json, worst of a_L, P0, kappa, read by a script apart from this code).
  const Selection rough = select_model(e, at(0.5), s, 0.05, false);
  CHECK(rough.model == Model::extended);
  CHECK(*rough.error_bound == Approx(0.0193 + 1e-3).margin(1e-4));
  CHECK(select_model(e, at(0.5), s, 0.01, false).model == Model::full);
  // Asking for gamma too changes the answer: gamma = 1.5 P0' a_L'^2 - 1 magnifies the others'
  // errors about threefold near gamma = 1/2 (Hertz 4.9 %, compact 3.4 %, extended 0.82 % on those
  // first rows).
  CHECK(select_model(e, at(1.2e-3), OutputSet::scalars(), 0.02, false).model == Model::extended);
  CHECK(select_model(e, at(1.2e-3), OutputSet::scalars(), 0.005, false).model == Model::full);
  // Below the sweep's smallest tau the data say nothing: full model.
  CHECK(select_model(e, {0.01, 5.0, 0.0, 0.07}, s, 0.5, false).model == Model::full);
}
