// Gate kind "validation": read from a gates file, evaluated against V&V 20 rows (hand-made, so the
// verdict each row must get follows from validation_statistics.hpp's formulas).
#include <catch2/catch.hpp>
#include <cstdio>
#include <string>

#include "roughsphere/reports/gates.hpp"
#include "roughsphere/reports/validation_section.hpp"

using namespace roughsphere;
using namespace roughsphere::reports;

namespace {

std::string write_toml(const std::string& text) {
  char name[] = "/tmp/roughsphere-vgates-XXXXXX.toml";
  const int fd = mkstemps(name, 5);
  std::FILE* f = fdopen(fd, "w");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  return name;
}

/// A set of 4 points, D = 1 m, S = 1 + E_j, u_D = 1 %, u_input and u_num known and 0.
ValidationRow row_of(const std::string& set, std::vector<double> E) {
  validation::ModelComparison c;
  c.set = set;
  c.model = "compact";
  for (double e : E) {
    validation::PointComparison p;
    p.D_m = 1.0;
    p.S_m = 1.0 + e;
    p.solved = true;
    p.u_D_m = 0.01;
    p.u_input_m = 0.0;
    p.u_num_m = 0.0;
    c.points.push_back(p);
  }
  return validation_row(c);
}

}  // namespace

TEST_CASE("gates file: kind = \"validation\" rows are read apart from the bounds, and checked") {
  const std::string good = write_toml(
      "[[gate]]\nkind = \"validation\"\nmodel = \"full\"\nquantity = \"compliance\"\nset = \"all\"\n"
      "min_fraction_within = 0.9\n"
      "[[gate]]\nkind = \"bound\"\nmodel = \"compact\"\nquantity = \"compliance\"\nset = \"x\"\nmax_rms = 0.05\n");
  const GateTable t = read_gates_file(good);
  REQUIRE(t.validation.size() == 1);
  CHECK(t.validation[0].model == "full");
  CHECK(t.validation[0].quantity == Quantity::compliance);
  CHECK(*t.validation[0].min_fraction_within == 0.9);
  CHECK(t.validation[0].origin == good);
  REQUIRE(t.rows.size() == 1);  // the bound row
  CHECK(t.rows[0].max_rms == 0.05);
  CHECK(merge_gates_file(default_gates(), good).validation.size() == 1);

  auto refused = [](const std::string& body, const std::string& message) {
    const std::string path = write_toml(body);
    CHECK_THROWS_WITH(read_gates_file(path), Catch::Contains(message));
    std::remove(path.c_str());
  };
  const std::string head = "[[gate]]\nkind = \"validation\"\nmodel = \"full\"\nquantity = \"compliance\"\n";
  refused(head + "set = \"a\"\nmax_rms = 0.1\n", "unknown key 'max_rms' in a validation [[gate]]");
  refused(head + "set = \"a\"\nmin_fraction_within = 1.5\n", "min_fraction_within must be in [0, 1]");
  refused(head + "set = \"a\"\nmin_fraction_within = \"90%\"\n", "must be a number");
  refused(head, "lacks the required key 'set'");
  refused("[[gate]]\nkind = \"validaton\"\nmodel = \"full\"\n", "unknown gate kind 'validaton'");
  std::remove(good.c_str());
}

TEST_CASE("validation gate: fails when a model error is established or too few points are within") {
  // "ok": E = +-1 %, mean 0, u_val = 0.5 %: no error, all 4 within (|E| = 1 % <= 2 %).
  // "off": E = 3 % everywhere: mean 3 % > 2 x 0.5 %: established; none within (3 % > 2 %).
  // "spread": E = -2.5, 2.5, -0.5, 0.5 %: mean 0: no error; 2 of 4 within.
  const std::vector<ValidationRow> rows{row_of("ok", {0.01, -0.01, 0.01, -0.01}),
                                        row_of("off", {0.03, 0.03, 0.03, 0.03}),
                                        row_of("spread", {-0.025, 0.025, -0.005, 0.005})};
  auto gate = [](const std::string& set, std::optional<double> fraction = std::nullopt) {
    ValidationGateRow g;
    g.model = "compact";
    g.set = set;
    g.min_fraction_within = fraction;
    g.origin = "mine.toml";
    return g;
  };
  const auto out = evaluate_validation_gates({gate("ok"), gate("off"), gate("spread"), gate("spread", 0.75),
                                              gate("missing"), gate("all-measured")},
                                             rows, AllowMissing{});
  REQUIRE(out.size() == 6);
  CHECK(out[0].passed);
  CHECK(out[0].kind == "validation");
  CHECK_FALSE(out[1].passed);
  CHECK_THAT(describe(out[1]), Catch::Contains("model error established") && Catch::Contains("gate from mine.toml"));
  CHECK(out[1].measured_rms == Approx(0.03));  // |mean E|
  CHECK(out[1].limit == Approx(0.01));         // 2 u_val
  CHECK(out[2].passed);                        // no fraction asked
  CHECK_FALSE(out[3].passed);                  // 50 % < 75 %
  CHECK_THAT(out[3].note, Catch::Contains("2 of 4 points within"));
  CHECK_FALSE(out[4].passed);                  // a named set not in the run fails
  CHECK(out[5].skipped);                       // a pool with no set of its kind is skipped
  // "*" stands for every set of the model and quantity.
  CHECK(evaluate_validation_gates({gate("*")}, rows, AllowMissing{}).size() == 3);
}

TEST_CASE("validation gate: an unknown u_input cannot pass an uncovered error") {
  ValidationRow r = row_of("unknown", {0.03, 0.03, 0.03, 0.03});
  for (auto& p : r.points) p.u_input_m.reset();
  validation::ModelComparison c;
  c.set = r.set;
  c.model = r.model;
  c.points = r.points;
  c.unknown_inputs = {"sigma"};
  ValidationGateRow g;
  g.model = "compact";
  g.set = "unknown";
  const auto out = evaluate_validation_gates({g}, {validation_row(c)}, AllowMissing{});
  REQUIRE(out.size() == 1);
  CHECK_FALSE(out[0].passed);
  CHECK_THAT(out[0].note, Catch::Contains("undetermined") && Catch::Contains("state the uncertainty of sigma"));
}
