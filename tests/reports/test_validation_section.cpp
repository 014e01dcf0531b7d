// The report's validation section: rows per set and pooled apart by kind, u_val per point and per
// set in summary.json, "unknown" (never a number) where a set states no input uncertainty.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "roughsphere/reports/comparison.hpp"
#include "roughsphere/reports/validation_section.hpp"

using namespace roughsphere;
using namespace roughsphere::reports;

namespace {

validation::ModelComparison made(const std::string& set, bool synthetic, int n, double E,
                                 std::optional<double> u_input) {
  validation::ModelComparison c;
  c.set = set;
  c.model = "compact";
  c.synthetic = synthetic;
  for (int i = 0; i < n; ++i) {
    validation::PointComparison p;
    p.load_N = 1.0 + i;
    p.D_m = 2.0;
    p.S_m = 2.0 * (1.0 + E);
    p.solved = true;
    p.u_D_m = 0.04;  // 2 %
    p.u_num_m = 0.0;
    p.u_input_m = u_input;
    if (u_input) p.input_effects = {{"sigma", *u_input}};
    c.points.push_back(p);
  }
  if (!u_input) c.unknown_inputs = {"sigma", "m"};
  return c;
}

}  // namespace

TEST_CASE("validation rows: u_val per point and per set in JSON; unknown u_input is null and said") {
  std::vector<ValidationRow> rows{validation_row(made("a", true, 4, 0.01, 0.02)),
                                  validation_row(made("b", false, 4, 0.01, std::nullopt))};
  rows.push_back(pool_validation(rows, "compact", validation::Quantity::contact_radius, true));
  rows.push_back(pool_validation(rows, "compact", validation::Quantity::contact_radius, false));
  REQUIRE(rows[2].set == pooled_synthetic);
  CHECK(rows[2].stats.points == 4);  // only the synthetic set
  CHECK(rows[3].stats.points == 4);  // only the measured one

  const nlohmann::json j = validation_json(rows);
  REQUIRE(j.size() == 4);
  // Set a: per point u_val = sqrt(2^2 + 1^2) % of D (u_input 0.02 m of D = 2 m is 1 %).
  CHECK(j[0]["per_point"][0]["u_val_rel"].get<double>() == Approx(std::sqrt(5e-4)));
  // Of the mean: sqrt((2 %)^2 / 4 + (1 %)^2) = sqrt(2) %.
  CHECK(j[0]["u_val_rel"].get<double>() == Approx(std::sqrt(2e-4)));
  CHECK(j[0]["verdict"] == "no model error established");
  CHECK(j[1]["u_input_rel"].is_null());
  CHECK(j[1]["per_point"][0]["u_input_rel"].is_null());
  CHECK(j[1]["u_val_complete"] == false);
  CHECK(j[1]["unknown_inputs"] == nlohmann::json({"sigma", "m"}));
  CHECK(j[3]["u_input_rel"].is_null());  // a pool with an unknown set is unknown

  const std::string md = validation_markdown(rows);
  CHECK(md.find("unknown (not stated: sigma, m)") != std::string::npos);
  CHECK(md.find("(lower bound)") != std::string::npos);
  CHECK(md.find("| a (synthetic) | compact | contact_radius | sigma |") != std::string::npos);
  const std::string csv = validation_csv(rows);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 1 + 8);  // header and the sets' points, no pools
}
