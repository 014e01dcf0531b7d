// The synthetic-set generator: portable random numbers, the scatter model, determinism,
// provenance, and the shipped families' coverage of alpha and tau.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <set>

#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/generator.hpp"
#include "roughsphere/datasets/portable_random.hpp"
#include "roughsphere/datasets/store.hpp"
#include "temp_dir.hpp"

using namespace roughsphere;
using namespace roughsphere::datasets;
using Catch::Matchers::Contains;

namespace {

// Effective modulus (Eq. 1) and Hertz radius (docs/equations.md sec. 1), written out here so that this
// test does not depend on the model library.
double eprime(const DataSet& s) {
  return 1.0 / ((1 - s.nu1 * s.nu1) / s.E1_Pa + (1 - s.nu2 * s.nu2) / s.E2_Pa);
}
double hertz_radius(const DataSet& s, double F) { return std::cbrt(0.75 * F * s.rho_m / eprime(s)); }

// A stand-in truth with the Hertz answers: a_L = a_H, kappa = a_H^2 / rho.
TruthPoint hertz_truth(const DataSet& s, double F) {
  const double a = hertz_radius(s, F);
  return {a, a * a / s.rho_m, true, ""};
}

SyntheticFamily test_family(std::vector<double> loads, bool compliance = true) {
  SyntheticFamily f = shipped_families().at(4);  // a steel-steel family with c1, c2
  f.specimen.name = "test-family";
  f.load_N = std::move(loads);
  f.measure_compliance = compliance;
  return f;
}

}  // namespace

TEST_CASE("std::mt19937_64 is the engine the standard specifies", "[datasets][random]") {
  // C++ standard [rand.predef]: the 10000th output of a default-constructed mt19937_64.
  std::mt19937_64 engine;
  engine.discard(9999);
  CHECK(engine() == 9981545732273789042ull);
}

TEST_CASE("portable_log agrees with std::log to a few ulp", "[datasets][random]") {
  double worst = 0.0, worst_x = 0.0;
  for (double x = 1e-300; x < 1e300; x *= 1.37) {
    for (const double y : {x, std::nextafter(x, 0.0), x * 0.70710678, x * 1.41421356}) {
      const double ref = std::log(y);
      const double err = std::abs(portable_log(y) - ref) / std::max(std::abs(ref), 1e-300);
      if (err > worst) worst = err, worst_x = y;
    }
  }
  // Near 1, where ln x -> 0 and relative accuracy is hardest.
  for (double d = 1e-15; d < 0.5; d *= 1.7)
    for (const double y : {1.0 + d, 1.0 - d}) {
      const double ref = std::log(y);
      const double err = std::abs(portable_log(y) - ref) / std::abs(ref);
      if (err > worst) worst = err, worst_x = y;
    }
  INFO("worst relative difference " << worst << " at x = " << worst_x);
  CHECK(worst < 4 * std::numeric_limits<double>::epsilon());
  CHECK(portable_log(1.0) == 0.0);
}

TEST_CASE("PortableNormal matches an independent implementation and has N(0,1) moments",
          "[datasets][random]") {
  // Reference values from an independent Python implementation of mt19937_64 (checked against the
  // standard's 10000th value) and the polar method with math.log, seed 42.
  const double reference[] = {1.2938204232729367, 0.7049882664208599, 0.3979773961837887,
                              -0.5740948067202614, 1.118555052457478, -1.9066853448304657};
  PortableNormal normal(42);
  for (const double r : reference) CHECK(normal() == Approx(r).epsilon(1e-14));

  PortableNormal n2(7);
  const int count = 200000;
  double sum = 0, sum2 = 0, sum4 = 0;
  int within_one = 0;
  for (int i = 0; i < count; ++i) {
    const double z = n2();
    sum += z;
    sum2 += z * z;
    sum4 += z * z * z * z;
    within_one += std::abs(z) < 1.0;
  }
  const double mean = sum / count, var = sum2 / count - mean * mean;
  // Tolerances: about 5 standard errors (SE of the mean 1/sqrt(n) = 0.0022, of the variance
  // sqrt(2/n) = 0.0032, of P(|z| < 1) sqrt(0.683 * 0.317 / n) = 0.001, of E z^4 sqrt(96/n) = 0.022).
  CHECK(std::abs(mean) < 0.011);
  CHECK(std::abs(var - 1.0) < 0.016);
  CHECK(std::abs(double(within_one) / count - 0.682689) < 0.005);
  CHECK(std::abs(sum4 / count - 3.0) < 0.11);
}

TEST_CASE("generated sets are deterministic and carry their provenance", "[datasets][generator]") {
  const SyntheticFamily f = test_family({1, 2, 5, 10, 20, 50});
  const DataSet a = generate_set(f, hertz_truth, "hertz (test)", 123, "9.9.9");
  const DataSet b = generate_set(f, hertz_truth, "hertz (test)", 123, "9.9.9");
  const DataSet c = generate_set(f, hertz_truth, "hertz (test)", 124, "9.9.9");
  CHECK(validation_errors(a).empty());
  CHECK(a.contact_radius_m == b.contact_radius_m);
  CHECK(a.compliance_m == b.compliance_m);
  CHECK(a.contact_radius_m != c.contact_radius_m);
  CHECK(a.synthetic);
  CHECK(a.load_N == f.load_N);
  CHECK_THAT(a.source, Contains(generator_name) && Contains("v1") && Contains("roughsphere 9.9.9") &&
                           Contains("truth model: hertz (test)") && Contains("master seed 123") &&
                           Contains("Synthetic: not a measurement"));
  char seed_text[32];
  std::snprintf(seed_text, sizeof seed_text, "set seed 0x%016llx",
                static_cast<unsigned long long>(set_seed(123, "test-family")));
  CHECK_THAT(a.source, Contains(seed_text));
  CHECK_THAT(a.notes, Contains("Scatter model") && Contains("s = 3 % for the contact radius") &&
                          Contains("4 % for the compliance"));
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a.contact_radius_uncertainty_m[i] == 0.03 * a.contact_radius_m[i]);
    // Readings lie near the truth: within 12.2 s (the bound of the polar method's deviates).
    CHECK(std::abs(a.contact_radius_m[i] / hertz_radius(f.specimen, a.load_N[i]) - 1) < 12.2 * 0.03);
  }
  // A per-set stream: the seed depends on the set's name, not on its position.
  CHECK(set_seed(123, "a") != set_seed(123, "b"));
  SyntheticFamily radius_only = f;
  radius_only.measure_compliance = false;
  CHECK(generate_set(radius_only, hertz_truth, "x", 123, "9").compliance_m.empty());
}

TEST_CASE("the scatter has the documented relative standard deviation", "[datasets][generator]") {
  std::vector<double> loads;
  for (int i = 0; i < 4000; ++i) loads.push_back(1.0 + 0.01 * i);
  const SyntheticFamily f = test_family(loads);
  const DataSet s = generate_set(f, hertz_truth, "hertz", 99, "0");
  double sa = 0, sa2 = 0, sk = 0, sk2 = 0, sak = 0;
  const double n = double(loads.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double a = hertz_radius(f.specimen, s.load_N[i]);
    const double ea = s.contact_radius_m[i] / a - 1.0;
    const double ek = s.compliance_m[i] / (a * a / f.specimen.rho_m) - 1.0;
    sa += ea, sa2 += ea * ea, sk += ek, sk2 += ek * ek, sak += ea * ek;
  }
  // Mean relative error 0 (SE 0.03/sqrt(4000) = 0.00047), sd 0.03 and 0.04 (SE about 1.1 %),
  // radius and compliance errors independent (SE of the correlation 1/sqrt(n) = 0.016).
  CHECK(std::abs(sa / n) < 0.0025);
  CHECK(std::abs(sk / n) < 0.0032);
  CHECK(std::sqrt(sa2 / n) == Approx(0.03).epsilon(0.06));
  CHECK(std::sqrt(sk2 / n) == Approx(0.04).epsilon(0.06));
  CHECK(std::abs(sak / n / (0.03 * 0.04)) < 0.08);
}

TEST_CASE("the generator refuses failed truths, missing models and excessive scatter",
          "[datasets][generator]") {
  const SyntheticFamily f = test_family({1, 2, 3});
  const TruthModel failing = [](const DataSet& s, double F) {
    TruthPoint t = hertz_truth(s, F);
    if (F > 2.5) t = {0.0, 0.0, false, "did not converge"};
    return t;
  };
  CHECK_THROWS_WITH(generate_set(f, failing, "flaky", 1, "0"),
                    Contains("family 'test-family'") && Contains("at load 3 N") && Contains("did not converge"));
  SyntheticFamily noisy = f;
  noisy.scatter.contact_radius_rel_sd = 0.2;
  CHECK_THROWS_WITH(generate_set(noisy, hertz_truth, "h", 1, "0"), Contains("must be in 0 < s <= 0.05"));

  GeneratorOptions options;
  options.truths["compact"] = hertz_truth;
  CHECK_THROWS_WITH(generate_synthetic_sets({f}, options),
                    Contains("needs truth model 'full'") && Contains("available: compact"));
  options.truth_override = "compact";
  const auto files = generate_synthetic_sets({f}, options);
  REQUIRE(files.count("synthetic-compact.h5") == 1);
  CHECK_THAT(files.at("synthetic-compact.h5").at(0).source, Contains("truth model: compact"));
}

TEST_CASE("generated files are identical bytes on every run", "[datasets][generator]") {
  GeneratorOptions options;
  options.program_version = "0.0.0-test";
  options.truths["full"] = hertz_truth;
  options.truths["greenwood-tripp"] = hertz_truth;
  test::TempDir dir;
  for (const char* run : {"one", "two"}) {
    std::filesystem::create_directories(dir / run);
    for (const auto& [file, sets] : generate_synthetic_sets(shipped_families(), options))
      write_data_file(dir / run / file, sets, Overwrite::refuse);
  }
  for (const char* file : {"synthetic-full.h5", "synthetic-greenwood-tripp.h5", "synthetic-full-drawn-inputs.h5"}) {
    INFO(file);
    const std::string one = test::read_bytes(dir / "one" / file);
    CHECK(one.size() > 10000);
    CHECK(one == test::read_bytes(dir / "two" / file));
  }
}

TEST_CASE("the shipped families cover the experiments' range", "[datasets][generator]") {
  // Paper, experiments section: steel-steel and steel-copper, alpha about 0.01 to 20 (Fig. 10),
  // radius for all sets, compliance for some; issue 4 asks for a Greenwood-Tripp family too.
  std::set<std::string> names;
  double alpha_min = 1e9, alpha_max = 0, tau_min = 1e9, tau_max = 0;
  int steel_copper = 0, with_compliance = 0, greenwood_tripp = 0;
  for (const SyntheticFamily& f : shipped_families()) {
    const DataSet& s = f.specimen;
    INFO(s.name);
    CHECK(names.insert(s.name).second);
    DataSet filled = s;
    filled.source = "x";
    filled.load_N = f.load_N;
    filled.contact_radius_m.assign(f.load_N.size(), 1e-4);
    CHECK(validation_errors(filled).empty());
    // Slope from Lambert-Fletcher (docs/equations.md sec. 3), to the 3 significant digits the table
    // keeps: half a unit in the third digit is at most 0.5 % of the value.
    CHECK(s.slope == Approx(0.076 * std::pow(s.sigma_m * 1e6, 0.52)).epsilon(0.005));
    CHECK(s.sigma_m >= 0.1e-6);
    CHECK(s.sigma_m <= 10e-6);
    steel_copper += s.E2_Pa < s.E1_Pa;
    with_compliance += f.measure_compliance;
    if (f.truth == "greenwood-tripp") {
      ++greenwood_tripp;
      CHECK(s.mu.has_value());
    } else {
      CHECK(f.truth == "full");
    }
    for (const double F : f.load_N) {
      // alpha = sigma rho / a_H^2, tau = rho / a_H (docs/equations.md sec. 2).
      const double aH = hertz_radius(s, F);
      alpha_min = std::min(alpha_min, s.sigma_m * s.rho_m / (aH * aH));
      alpha_max = std::max(alpha_max, s.sigma_m * s.rho_m / (aH * aH));
      tau_min = std::min(tau_min, s.rho_m / aH);
      tau_max = std::max(tau_max, s.rho_m / aH);
    }
  }
  INFO("alpha " << alpha_min << " to " << alpha_max << ", tau " << tau_min << " to " << tau_max);
  CHECK(alpha_min <= 0.01);
  CHECK(alpha_max >= 18);
  CHECK(alpha_max <= 25);
  CHECK(tau_max / tau_min > 50);
  CHECK(steel_copper >= 3);
  CHECK(with_compliance >= 4);
  CHECK(with_compliance < int(shipped_families().size()));
  CHECK(greenwood_tripp >= 1);
}

TEST_CASE("drawn inputs: the truth sees drawn sigma, m, c1; the set states nominal and s", "[datasets][generator]") {
  SyntheticFamily f = test_family({1, 10, 100});
  const DataSet plain = generate_set(f, hertz_truth, "hertz", 7, "0.0.0-test");
  f.drawn_inputs = InputDraws{0.10, 0.15, 0.10};
  std::vector<DataSet> seen;
  const TruthModel recording = [&seen](const DataSet& s, double F) {
    seen.push_back(s);
    return hertz_truth(s, F);
  };
  const DataSet drawn = generate_set(f, recording, "hertz", 7, "0.0.0-test");
  REQUIRE(seen.size() == 3);
  const DataSet& truth = seen.front();
  for (const DataSet& s : seen) CHECK(s.sigma_m == truth.sigma_m);  // one draw per set, not per load
  // Drawn: different from the nominal, within the truncation |z| <= 3.
  CHECK(truth.sigma_m != f.specimen.sigma_m);
  CHECK(std::abs(truth.sigma_m / f.specimen.sigma_m - 1.0) <= 3 * 0.10);
  CHECK(std::abs(truth.slope / f.specimen.slope - 1.0) <= 3 * 0.15);
  CHECK(std::abs(*truth.c1_Pa / *f.specimen.c1_Pa - 1.0) <= 3 * 0.10);
  CHECK(truth.c2 == f.specimen.c2);  // not drawn
  // The set states the nominal values and the relative uncertainties; the rest exact.
  CHECK(drawn.sigma_m == f.specimen.sigma_m);
  CHECK(drawn.slope == f.specimen.slope);
  REQUIRE(drawn.input_uncertainty);
  const auto& u = *drawn.input_uncertainty;
  CHECK(u.at("sigma").relative);
  CHECK(u.at("sigma").value == 0.10);
  CHECK(u.at("m").value == 0.15);
  CHECK(u.at("c1").value == 0.10);
  CHECK(u.at("load").value == 0.0);
  CHECK(u.at("c2").value == 0.0);
  CHECK_THAT(drawn.notes, Contains("Inputs drawn per set") && Contains("drawn: sigma "));
  // The readings' scatter comes from its own stream: with the Hertz stand-in (which ignores sigma,
  // m and c1) the readings are the same bits with or without draws.
  CHECK(drawn.contact_radius_m == plain.contact_radius_m);
  CHECK(drawn.compliance_m == plain.compliance_m);
  // Out of range: refused, naming the family.
  f.drawn_inputs->slope_rel_sd = 0.5;
  CHECK_THROWS_WITH(generate_set(f, hertz_truth, "hertz", 7, "0.0.0-test"),
                    Contains("test-family") && Contains("0 <= s <= 0.2"));
}

TEST_CASE("drawn-inputs families go to their own file", "[datasets][generator]") {
  GeneratorOptions options;
  options.program_version = "0.0.0-test";
  options.truths["full"] = hertz_truth;
  options.truths["greenwood-tripp"] = hertz_truth;
  const auto files = generate_synthetic_sets(shipped_families(), options);
  REQUIRE(files.count("synthetic-full-drawn-inputs.h5"));
  for (const DataSet& s : files.at("synthetic-full-drawn-inputs.h5")) {
    CHECK(s.name.rfind("di-", 0) == 0);
    CHECK(s.input_uncertainty->at("sigma").value > 0.0);
  }
  for (const DataSet& s : files.at("synthetic-full.h5")) CHECK(s.input_uncertainty->at("sigma").value == 0.0);
}
