// compare_set: the models a set runs through, S against D per point, u_input propagated from the
// set's [uncertainty] table (checked against central differences of the compact model computed
// here, independently of the propagation's automatic derivatives), u_num per model.
#include <catch2/catch.hpp>
#include <cmath>

#include "roughsphere/model/compact.hpp"
#include "roughsphere/validation/point_comparison.hpp"
#include "roughsphere/validation/set_contact.hpp"
#include "roughsphere/validation/validation_statistics.hpp"

using namespace roughsphere;
using namespace roughsphere::validation;
using Catch::Matchers::WithinRel;

namespace {

/// A steel-on-steel set whose radius readings are the compact model's values times `factor`.
datasets::DataSet compact_made_set(double factor) {
  datasets::DataSet s;
  s.name = "made";
  s.E1_Pa = s.E2_Pa = 207e9;
  s.nu1 = s.nu2 = 0.3;
  s.rho_m = 12.7e-3;
  s.sigma_m = 1.2e-6;
  s.slope = 0.0836;
  s.load_N = {2.0, 5.0, 10.0, 20.0};
  for (double F : s.load_N) {
    const double a = compact_model(contact_of(s, F)).a_L_m * factor;
    s.contact_radius_m.push_back(a);
    s.contact_radius_uncertainty_m.push_back(0.01 * a);
  }
  return s;
}

const ModelComparison& row(const std::vector<ModelComparison>& rows, const std::string& model) {
  for (const ModelComparison& r : rows)
    if (r.model == model) return r;
  FAIL("no row for " << model);
  return rows.front();
}

}  // namespace

TEST_CASE("compare_set: models by what the set gives; S, D and E per point") {
  datasets::DataSet s = compact_made_set(1.02);
  Options o;
  auto rows = compare_set(s, o);
  CHECK(models_for(s) == std::vector<std::string>{"hertz", "compact"});  // no microhardness, no mu
  REQUIRE(rows.size() == 2);  // radius only
  const ModelComparison& compact = row(rows, "compact");
  REQUIRE(compact.points.size() == 4);
  for (const PointComparison& p : compact.points) {
    CHECK(p.solved);
    CHECK_THAT(p.E_rel(), WithinRel(1.0 / 1.02 - 1.0, 1e-9));  // S = D / 1.02
    CHECK(p.u_num_m == 0.0);   // a closed form
    CHECK_FALSE(p.u_input_m);  // no [uncertainty] table: unknown
  }
  CHECK(compact.unknown_inputs.size() == 8);  // rho E1 nu1 E2 nu2 sigma m load
  s.c1_Pa = 6.27e9;
  s.c2 = -0.23;
  s.mu = 4.0;
  CHECK(models_for(s) == std::vector<std::string>{"hertz", "compact", "extended", "full", "gt"});
}

TEST_CASE("compare_set: u_input of the compact model is the first-order propagation of sigma's") {
  datasets::DataSet s = compact_made_set(1.0);
  s.input_uncertainty.emplace();
  for (const char* k : {"rho", "E1", "nu1", "E2", "nu2", "m", "load"}) (*s.input_uncertainty)[k] = {};
  (*s.input_uncertainty)["sigma"] = {0.10, true};
  const auto rows = compare_set(s, Options{});
  const ModelComparison& compact = row(rows, "compact");
  for (std::size_t i = 0; i < s.size(); ++i) {
    const PointComparison& p = compact.points[i];
    REQUIRE(p.u_input_m);
    // Independent check: central difference of a_L in sigma, times u_sigma = 0.12 um.
    ContactParameters up = contact_of(s, s.load_N[i]), down = up;
    const double h = 1e-4 * s.sigma_m;
    up.sigma_m += h;
    down.sigma_m -= h;
    const double dadsigma = (compact_model(up).a_L_m - compact_model(down).a_L_m) / (2 * h);
    CHECK_THAT(*p.u_input_m, WithinRel(std::abs(dadsigma) * 0.12e-6, 1e-5));
    REQUIRE(p.input_effects.size() == 1);
    CHECK(p.input_effects[0].key == "sigma");
  }
  // Hertz does not depend on sigma: its u_input is 0, known.
  for (const PointComparison& p : row(rows, "hertz").points) CHECK(p.u_input_m == 0.0);
  const ValidationStatistics st = validation_statistics(compact);
  REQUIRE(st.u_input);
  CHECK(*st.u_input > 0.0);
  CHECK(st.verdict == Verdict::no_error_established);  // S = D exactly
}

TEST_CASE("compare_set: the full model's u_num from its grid convergence, small and positive") {
  datasets::DataSet s = compact_made_set(1.0);
  s.load_N.resize(1);
  s.contact_radius_m.resize(1);
  s.contact_radius_uncertainty_m.resize(1);
  s.c1_Pa = 6.27e9;
  s.c2 = -0.23;
  // Keep the rows: a reference into compare_set's temporary dangles (ASan: heap-use-after-free).
  const std::vector<ModelComparison> rows = compare_set(s, Options{});
  const ModelComparison& full = row(rows, "full");
  REQUIRE(full.points.size() == 1);
  REQUIRE(full.points[0].solved);
  REQUIRE(full.points[0].u_num_m);
  // The default grid resolves a_L to well under 1 % (grid_convergence tests); a GCI is > 0.
  CHECK(*full.points[0].u_num_m > 0.0);
  CHECK(*full.points[0].u_num_m < 0.01 * full.points[0].S_m);
  // Without uncertainties asked, u_num is not estimated.
  Options off;
  off.uncertainties = false;
  CHECK_FALSE(row(compare_set(s, off), "full").points[0].u_num_m);
}
