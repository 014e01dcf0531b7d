// The one table of parameter ranges (model/include/roughsphere/model/parameter_ranges.hpp) is what
// every reader checks: the same boundary values go through the model's validate(), the data-set
// validator and the metadata importer, and each value is accepted by all three or refused by all
// three. The boundary values are the table's own ends and the nearest doubles beyond them, so
// the test follows the table if an end is moved.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

#include "example_sets.hpp"
#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/dataset.hpp"
#include "roughsphere/datasets/metadata.hpp"
#include "roughsphere/model/contact.hpp"
#include "roughsphere/model/invalid_input.hpp"
#include "roughsphere/model/parameter_ranges.hpp"
#include "temp_dir.hpp"

using namespace roughsphere;

namespace {

// Just inside and just outside each end of a range, plus NaN and infinity.
std::vector<double> boundary_values(const ranges::Range& r) {
  const double inf = std::numeric_limits<double>::infinity();
  const double lo_in = r.lo_open ? std::nextafter(r.lo, inf) : r.lo;
  const double hi_in = r.hi_open ? std::nextafter(r.hi, -inf) : r.hi;
  return {lo_in, std::nextafter(lo_in, -inf), hi_in, std::nextafter(hi_in, inf),
          std::nan(""), inf, -inf, 0.5 * (lo_in + hi_in)};
}

bool model_accepts(const std::function<void()>& f) {
  try {
    f();
    return true;
  } catch (const InvalidInput&) {
    return false;
  }
}

std::string toml_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s.precision(17);
  s << v;
  std::string t = s.str();
  if (t.find_first_of(".e") == std::string::npos) t += ".0";
  return t;
}

// The importer's metadata file with one key's value replaced.
std::string metadata_with(const std::string& key, double value, bool smooth) {
  std::map<std::string, std::string> v{{"E1", "207e9"}, {"nu1", "0.3"}, {"E2", "119e9"},
                                       {"nu2", "0.33"},  {"rho", "0.0127"}, {"sigma", "1.2e-6"},
                                       {"m", "0.083"},   {"c1", "1.5e9"}, {"c2", "-0.1"}};
  v[key] = toml_number(value);
  if (smooth) v["sigma"] = "0.0";
  std::string text =
      "name = \"n\"\ntitle = \"t\"\nsource = \"s\"\nsynthetic = true\nmaterials = \"x\"\n";
  for (const auto& [k, x] : v) text += k + " = " + x + "\n";
  return text;
}

bool importer_accepts(const std::string& key, double value, bool smooth) {
  test::TempDir dir;
  const auto path = dir / "meta.toml";
  test::write_text(path, metadata_with(key, value, smooth));
  try {
    datasets::read_metadata_toml(path);
    return true;
  } catch (const datasets::DataError&) {
    return false;
  }
}

struct Entry {
  const ranges::Range* range;
  const char* toml_key;                                  ///< the importer's key ("" if none)
  std::function<void(datasets::DataSet&, double)> set;   ///< into a data set
  std::function<void(double)> model;                     ///< through the model's own check
  bool smooth = false;  ///< sigma = 0 everywhere, so that sigma < rho holds at any radius
};

}  // namespace

TEST_CASE("model, data-set validator and importer accept exactly the table's ranges",
          "[datasets][ranges]") {
  auto with = [](auto change, bool smooth = false) {
    return [change, smooth](double v) {
      ContactParameters c{0.0127, 112e9, smooth ? 0.0 : 1.2e-6, 0.083, 10.0};
      change(c, v);
      validate(c);
    };
  };
  const ElasticMaterial steel{207e9, 0.3};
  const std::vector<Entry> entries{
      {&ranges::rho_m, "rho", [](auto& s, double v) { s.rho_m = v; },
       with([](ContactParameters& c, double v) { c.rho_m = v; }, true), true},
      {&ranges::sigma_m, "sigma", [](auto& s, double v) { s.sigma_m = v; },
       with([](ContactParameters& c, double v) { c.sigma_m = v; })},
      {&ranges::slope, "m", [](auto& s, double v) { s.slope = v; },
       with([](ContactParameters& c, double v) { c.slope = v; })},
      {&ranges::load_N, "", [](auto& s, double v) { s.load_N[0] = v; },
       with([](ContactParameters& c, double v) { c.load_N = v; })},
      {&ranges::E_Pa, "E1", [](auto& s, double v) { s.E1_Pa = v; },
       [steel](double v) { effective_modulus_Pa({v, 0.3}, steel); }},
      {&ranges::nu, "nu2", [](auto& s, double v) { s.nu2 = v; },
       [steel](double v) { effective_modulus_Pa(steel, {207e9, v}); }},
      {&ranges::c2, "c2", [](auto& s, double v) { s.c2 = v; },
       [](double v) { ranges::require(ranges::c2, v); }},
  };
  for (const Entry& e : entries) {
    for (const double v : boundary_values(*e.range)) {
      INFO(e.range->name << " = " << toml_number(v));
      const bool inside = ranges::contains(*e.range, v);
      // sigma = 0 is the smooth case, which needs no slope; the set's slope stays positive.
      datasets::DataSet s = test::example_set();
      if (e.smooth) s.sigma_m = 0.0;
      e.set(s, v);
      CHECK(datasets::validation_errors(s).empty() == inside);
      CHECK(model_accepts([&] { e.model(v); }) == inside);
      if (*e.toml_key) CHECK(importer_accepts(e.toml_key, v, e.smooth) == inside);
    }
  }
}

TEST_CASE("the range message names the value, unit, interval and reason", "[datasets][ranges]") {
  CHECK(ranges::outside_message(ranges::sigma_m, 2e-3, "sigma") ==
        "sigma = 0.002 m is outside [0, 0.001] m (an RMS roughness up to 1 mm; 0 is the smooth "
        "(Hertz) case; a bare number is metres)");
  CHECK(ranges::allowed(ranges::nu) == "(-1, 0.5)");
  CHECK_FALSE(ranges::contains(ranges::nu, -1.0));
  CHECK_FALSE(ranges::contains(ranges::slope, std::nan("")));
  // sigma: 0 (smooth) is in, -0 is not (an import took it, the report then failed); nonzero
  // values start at 1e-30 m (a subnormal sigma crashed the Greenwood-Tripp solve).
  CHECK(ranges::contains(ranges::sigma_m, 0.0));
  CHECK_FALSE(ranges::contains(ranges::sigma_m, -0.0));
  CHECK_FALSE(ranges::contains(ranges::sigma_m, 1e-320));
  CHECK(ranges::contains(ranges::sigma_m, 1e-30));
  CHECK_THAT(ranges::outside_message(ranges::sigma_m, 1e-31, "sigma"),
             Catch::Contains("; a nonzero value must be at least 1e-30 m"));
}
