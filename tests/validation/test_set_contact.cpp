// The validation layer's view of a data set: contacts, microhardness, Hertz groups, normalised
// readings, and the input-uncertainty problem built from the set's [uncertainty] table.
#include <catch2/catch.hpp>
#include <cmath>

#include "roughsphere/model/hertz.hpp"
#include "roughsphere/validation/input_problem.hpp"
#include "roughsphere/validation/set_contact.hpp"

using namespace roughsphere;
using namespace roughsphere::validation;
using Catch::Matchers::WithinRel;

namespace {

datasets::DataSet steel_set() {
  datasets::DataSet s;
  s.name = "t";
  s.E1_Pa = s.E2_Pa = 207e9;
  s.nu1 = s.nu2 = 0.3;
  s.rho_m = 12.7e-3;
  s.sigma_m = 1.2e-6;
  s.slope = 0.0836;
  s.c1_Pa = 6.27e9;
  s.c2 = -0.23;
  s.load_N = {10.0, 100.0};
  s.contact_radius_m = {0.2e-3, 0.4e-3};
  s.contact_radius_uncertainty_m = {0.006e-3, 0.012e-3};
  return s;
}

}  // namespace

TEST_CASE("contact_of: E' from Eq. 1 of the bodies, or the given E' when the set gives one") {
  datasets::DataSet s = steel_set();
  // Eq. 1: 1/E' = 2 (1 - 0.3^2) / 207 GPa, E' = 207 / 1.82 GPa = 113.736 GPa.
  CHECK_THAT(contact_of(s, 10.0).Eprime_Pa, WithinRel(207e9 / 1.82, 1e-12));
  CHECK(contact_of(s, 10.0).load_N == 10.0);
  s.Eprime_Pa = 114e9;
  CHECK(contact_of(s, 10.0).Eprime_Pa == 114e9);
}

TEST_CASE("hardness_of: c1 and c2 before H_mic, nothing when neither is given") {
  datasets::DataSet s = steel_set();
  REQUIRE(hardness_of(s));
  CHECK(hardness_of(s)->c1_Pa == 6.27e9);
  s.c1_Pa.reset();
  s.c2.reset();
  CHECK_FALSE(hardness_of(s));
  s.H_mic_Pa = 2e9;
  REQUIRE(hardness_of(s));
  CHECK(hardness_of(s)->c1_Pa == 2e9);
  CHECK(hardness_of(s)->c2 == 0.0);
}

TEST_CASE("normalised_points: readings over Hertz's, each quantity with its own uncertainty") {
  const datasets::DataSet s = steel_set();
  const auto points = normalised_points(s);
  REQUIRE(points.size() == 2);
  const HertzResult h = hertz(contact_of(s, 100.0));
  CHECK_THAT(*points[1].a_L_ratio, WithinRel(0.4e-3 / h.a_H_m, 1e-12));
  CHECK_THAT(*points[1].a_L_rel_uncertainty, WithinRel(0.03, 1e-12));
  CHECK_FALSE(points[1].kappa_ratio);  // compliance not measured
  CHECK_FALSE(points[1].kappa_rel_uncertainty);
  // alpha = sigma rho / a_H^2 (Eq. 4)
  CHECK_THAT(points[1].alpha, WithinRel(1.2e-6 * 12.7e-3 / (h.a_H_m * h.a_H_m), 1e-12));
}

TEST_CASE("input_problem: nothing invented; the stated uncertainties, absolute or relative") {
  datasets::DataSet s = steel_set();
  // No [uncertainty] table: every input is unknown, no problem.
  CHECK(unknown_input_keys(s, uncertainty::Model::compact).size() ==
        input_keys(s, uncertainty::Model::compact).size());
  CHECK_FALSE(input_problem(s, uncertainty::Model::compact, 10.0));

  s.input_uncertainty.emplace();
  for (const char* k : {"rho", "E1", "nu1", "E2", "nu2", "load"}) (*s.input_uncertainty)[k] = {};
  // Hertz does not use the roughness: known without sigma and m. The compact model needs them.
  CHECK(unknown_input_keys(s, uncertainty::Model::hertz).empty());
  CHECK(unknown_input_keys(s, uncertainty::Model::compact) == std::vector<std::string>{"sigma", "m"});
  (*s.input_uncertainty)["sigma"] = {0.10, true};   // 10 %
  (*s.input_uncertainty)["m"] = {0.005, false};     // absolute
  const auto p = input_problem(s, uncertainty::Model::compact, 10.0);
  REQUIRE(p);
  auto u_of = [&](const std::string& name) {
    for (const auto& in : p->inputs)
      if (in.name == name) return in.u;
    FAIL("no input " << name);
    return -1.0;
  };
  CHECK_THAT(u_of("sigma"), WithinRel(0.12e-6, 1e-12));  // 10 % of 1.2 um
  CHECK(u_of("m") == 0.005);
  CHECK(u_of("F") == 0.0);
  // The full model needs c1 and c2 besides.
  CHECK(unknown_input_keys(s, uncertainty::Model::full) == std::vector<std::string>{"c1", "c2"});
}
