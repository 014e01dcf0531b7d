// The bugs found by the fuzz harnesses (and while writing them), checked by message: each bad
// input is refused with the library's own error naming the file (and line) instead of crashing,
// overflowing or running into undefined behaviour; the inputs themselves are replayed from
// fuzz/regressions by the fuzz_replay_* tests.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "../../datasets/src/isolated_read.hpp"
#include "../datasets/temp_dir.hpp"
#include "roughsphere/datasets/csv_import.hpp"
#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/metadata.hpp"
#include "roughsphere/datasets/number_format.hpp"
#include "roughsphere/datasets/toml_guard.hpp"
#include "roughsphere/reports/gates.hpp"
#include "roughsphere/scenes/materials.hpp"
#include "roughsphere/scenes/scene.hpp"
#include "roughsphere/scenes/scene_error.hpp"
#include "roughsphere/units/units.hpp"
#include "../test_paths.hpp"

using namespace roughsphere;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

std::string shipped(const std::string& relative) {
  return std::string(roughsphere::test::source_dir()) + "/" + relative;
}

std::string slurp(const std::string& path) { return test::read_bytes(path); }

void expect_data_error(const std::function<void()>& f, const std::filesystem::path& file,
                       std::size_t line, const std::string& text) {
  try {
    f();
    FAIL("no error; expected " << text);
  } catch (const datasets::DataError& e) {
    INFO(e.what());
    CHECK(e.file() == file.string());
    CHECK(e.line() == line);
    CHECK_THAT(e.what(), StartsWith(file.string() + ":" + std::to_string(line) + ": ") && Contains(text));
  }
}

}  // namespace

TEST_CASE("CSV values that overflow or underflow once converted to SI are refused", "[fuzz][import]") {
  test::TempDir dir;
  const auto csv = dir / "points.csv";
  test::write_text(csv, "load [kN], compliance [m]\n1e306, 1\n");
  expect_data_error([&] { datasets::read_points_csv(csv); }, csv, 2,
                    "load = 1e306 kN is out of range once converted to SI (inf N)");
  test::write_text(csv, "load [N], compliance [nm]\n1, 2\n1, 1e-320\n");
  expect_data_error([&] { datasets::read_points_csv(csv); }, csv, 3,
                    "compliance = 1e-320 nm is out of range once converted to SI (0 m)");
  test::write_text(csv, "X,Y\n1, 1e306\n");
  expect_data_error(
      [&] { datasets::read_webplotdigitizer_csv(csv, "load [N]", "compliance [km]", "meta.toml", 4); },
      csv, 2, "compliance = 1e306 km is out of range once converted to SI (inf m)");
  // Exactly representable extremes still pass.
  test::write_text(csv, "load [N], compliance [nm], compliance_uncertainty [km]\n1e-290, 1e300, 0e9223372036854775807\n");
  const datasets::PointTable t = datasets::read_points_csv(csv);
  CHECK(t.load_N == std::vector<double>{1e-290});
  CHECK(t.compliance_m == std::vector<double>{1e291});
  CHECK(t.compliance_uncertainty_m == std::vector<double>{0.0});
}

TEST_CASE("a zero with a huge decimal exponent scales without integer overflow", "[fuzz][units]") {
  // The exponent used to be shifted by the unit's power of ten in a long: signed overflow.
  CHECK(units::parse_quantity("0e9223372036854775807km", units::Dimension::length) == 0.0);
  CHECK(units::parse_quantity("0e-9223372036854775808nm", units::Dimension::length) == 0.0);
  CHECK(units::parse_quantity("0e99999999999999999999999 GPa", units::Dimension::pressure) == 0.0);
  CHECK(datasets::parse_scaled_decimal("0e9223372036854775807", 1e3) == 0.0);
  CHECK(datasets::parse_scaled_decimal("0e-9223372036854775808", 1e-9) == 0.0);
  // Ordinary exponents keep the single rounding.
  CHECK(units::parse_quantity("0.81e0mm", units::Dimension::length) == 0.81e-3);
  CHECK(datasets::parse_scaled_decimal("8.1e-1", 1e-3) == 0.81e-3);
}

TEST_CASE("TOML nesting is measured outside strings and comments", "[fuzz][toml]") {
  using datasets::toml_line_nesting_beyond;
  CHECK(toml_line_nesting_beyond("a = [[1, 2], [3]]\n[t.u.v]\nx.y = { z = 1.5 }\n", 4) == 0);
  CHECK(toml_line_nesting_beyond("a = [[[[[1]]]]]\n", 4) == 1);
  CHECK(toml_line_nesting_beyond("ok = 1\n\nb.c.d.e.f = 1\n", 3) == 3);
  // Brackets and dots inside strings and comments do not count.
  const std::string quoted = "s = \"[[[[[.....\\\"[[[[\"\nl = '[[[[[....'\n# [[[[[[.....\n"
                             "m = \"\"\"\n[[[[[[\n\"\"\"\nn = '''[[[[[[\n'''\n";
  CHECK(toml_line_nesting_beyond(quoted, 2) == 0);
  // Many floats in one array are not nesting.
  CHECK(toml_line_nesting_beyond("a = [" + repeat("1.5, ", 500) + "2.5]\n", 3) == 0);
  // Every shipped TOML file is far below the limit.
  for (const char* file : {"scenes/materials.toml", "scenes/examples/bearing-ball.toml",
                           "scenes/examples/light-load-probe.toml", "scenes/examples/thermal-joint.toml",
                           "datasets/data/gates.toml", "datasets/examples/example-table.toml",
                           "datasets/examples/example-wpd.toml"}) {
    INFO(file);
    CHECK(toml_line_nesting_beyond(slurp(shipped(file)), 8) == 0);
    CHECK(datasets::first_line_not_utf8(slurp(shipped(file))) == 0);
  }
}

TEST_CASE("UTF-8 is checked as RFC 3629 defines it", "[fuzz][toml]") {
  using datasets::first_line_not_utf8;
  CHECK(first_line_not_utf8("") == 0);
  CHECK(first_line_not_utf8("a = '\xC2\xB5m \xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80 \xF4\x8F\xBF\xBF'\n") == 0);
  CHECK(first_line_not_utf8("\xEF\xBB\xBF" "a = 1\n") == 0);  // a byte-order mark is UTF-8
  CHECK(first_line_not_utf8("a = 1\nb = '\xCC'\n") == 2);    // lone lead byte
  CHECK(first_line_not_utf8("\n\n\x80") == 3);               // lone continuation byte
  CHECK(first_line_not_utf8("\xC0\x80") == 1);               // overlong NUL
  CHECK(first_line_not_utf8("\xE0\x9F\xBF") == 1);           // overlong 3-byte form
  CHECK(first_line_not_utf8("\xED\xA0\x80") == 1);           // UTF-16 surrogate
  CHECK(first_line_not_utf8("\xF4\x90\x80\x80") == 1);       // above U+10FFFF
  CHECK(first_line_not_utf8("\xF5\x80\x80\x80") == 1);
  CHECK(first_line_not_utf8("ok\n\xE2\x82") == 2);           // cut short at the end
}

TEST_CASE("invalid UTF-8 is refused before toml11 reads out of bounds", "[fuzz][toml]") {
  // toml11 3.7.1 (Debian 12) reads past its buffer when it reports invalid UTF-8 in a literal
  // string (ToruNiina/toml11#199); fuzz_scene found it as the 3 bytes '\xCC'.
  test::TempDir dir;
  const auto path = dir / "bad.toml";
  const scenes::MaterialTable materials = scenes::read_material_table(shipped("scenes/materials.toml"));
  struct Case {
    const char* text;
    std::size_t line;
  };
  for (const Case& c : {Case{"'\xCC'", 1}, Case{"description = '''\n\xCC'''\n", 2}, Case{"# \xCC\n", 1}}) {
    test::write_text(path, c.text);
    try {
      scenes::read_scene(path.string(), materials);
      FAIL("a scene with invalid UTF-8 was read");
    } catch (const scenes::SceneError& e) {
      INFO(e.what());
      CHECK(e.file() == path.string());
      CHECK(e.line() == c.line);
      CHECK_THAT(e.what(), Contains("not UTF-8"));
    }
    expect_data_error([&] { datasets::read_metadata_toml(path); }, path, c.line, "not UTF-8");
    CHECK_THROWS_WITH(reports::merge_gates_file(reports::default_gates(), path.string()),
                      StartsWith(path.string() + ":" + std::to_string(c.line) + ": not UTF-8"));
  }
}

TEST_CASE("deeply nested TOML is refused before toml11 overflows the stack", "[fuzz][toml]") {
  test::TempDir dir;
  const auto path = dir / "deep.toml";
  // 30 000 levels crashed even a release build (stack overflow in toml11's parser or destructor).
  const std::string deep_array = "# nested\na = " + repeat("[", 30000) + repeat("]", 30000) + "\n";
  const std::string deep_table = "a = " + repeat("{b=", 30000) + "1" + repeat("}", 30000) + "\n";
  const std::string deep_key = "\n\n" + repeat("a.", 100000) + "a = 1\n";
  struct Case {
    const std::string* text;
    std::size_t line;
  };
  for (const Case& c : {Case{&deep_array, 2}, Case{&deep_table, 1}, Case{&deep_key, 3}}) {
    test::write_text(path, *c.text);
    const scenes::MaterialTable& materials = [] () -> const scenes::MaterialTable& {
      static const scenes::MaterialTable t = scenes::read_material_table(shipped("scenes/materials.toml"));
      return t;
    }();
    try {
      scenes::read_scene(path.string(), materials);
      FAIL("a deeply nested scene was read");
    } catch (const scenes::SceneError& e) {
      INFO(e.what());
      CHECK(e.file() == path.string());
      CHECK(e.line() == c.line);
      CHECK_THAT(e.what(), Contains("nested more than 100 levels deep"));
    }
    CHECK_THROWS_AS(scenes::read_material_table(path.string()), scenes::SceneError);
    expect_data_error([&] { datasets::read_metadata_toml(path); }, path, c.line,
                      "nested more than 100 levels deep");
    CHECK_THROWS_WITH(reports::merge_gates_file(reports::default_gates(), path.string()),
                      StartsWith(path.string() + ":" + std::to_string(c.line) + ": nested more than 100"));
  }
}

TEST_CASE("an unknown key is named as TOML spells it, the empty key included", "[fuzz][scenes]") {
  // fuzz_scene found ''='c': the error named the key as "" (nothing after "scene.toml:1: ").
  test::TempDir dir;
  const auto path = dir / "scene.toml";
  const scenes::MaterialTable materials = scenes::read_material_table(shipped("scenes/materials.toml"));
  struct Case {
    const char* text;
    const char* key;
    std::size_t line;
  };
  for (const Case& c : {Case{"''='c'\n", "\"\"", 1}, Case{"\"a b\" = 1\n", "\"a b\"", 1},
                        Case{"\n[[contact]]\n\"q\\\"\\t\" = 1\n", "contact[0].\"q\\\"\\u0009\"", 3},
                        Case{"[[contact]]\nspeed = 1\n", "contact[0].speed", 2}}) {
    test::write_text(path, c.text);
    try {
      scenes::read_scene(path.string(), materials);
      FAIL("a scene with an unknown key was read");
    } catch (const scenes::SceneError& e) {
      INFO(e.what());
      CHECK(e.key() == c.key);
      CHECK(e.line() == c.line);
      CHECK_THAT(e.what(), StartsWith(path.string() + ":" + std::to_string(c.line) + ": " + c.key +
                                      ": unknown key (known here: "));
    }
  }
}

TEST_CASE("a reader process that exits without its report is a failure, not an empty DataError",
          "[fuzz][datasets]") {
  // fuzz_hdf5 (AddressSanitizer build): HDF5 overflowed a heap buffer in the child, the sanitizer
  // ended the child with exit status 1 and no report, and the parent took status 1 for "the
  // reader threw a DataError" and threw one with an empty message.
  const datasets::ReadOptions quick{true, 5};
  for (const int status : {0, 1, 2, 3}) {
    INFO("exit status " << status);
    CHECK_THROWS_WITH(datasets::detail::probe_in_child("f.h5", [status] { std::_Exit(status); }, quick),
                      "f.h5: cannot read (corrupt file?): the reader process failed (exit status " +
                          std::to_string(status) + ", no report)");
  }
  // The reports themselves are unchanged.
  CHECK_NOTHROW(datasets::detail::probe_in_child("f.h5", [] {}, quick));
  CHECK_THROWS_WITH(datasets::detail::probe_in_child("f.h5", [] { throw datasets::DataError("f.h5", 7, "bad"); }, quick),
                    "f.h5:7: bad");
  CHECK_THROWS_WITH(datasets::detail::probe_in_child("f.h5", [] { throw std::runtime_error("odd"); }, quick),
                    "f.h5: cannot read (corrupt file?): odd");
}
