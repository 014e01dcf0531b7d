// The subset TOML reader (scenes/toml_subset.hpp): every value kind, comments, escapes and lines
// as toml11 3.7.1 reads them (toml11 is the reference: each document is compared with toml11's,
// value by value and line by line), and everything else handed back to toml11.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>

#include "../datasets/temp_dir.hpp"
#include "roughsphere/datasets/toml_text.hpp"
#include "roughsphere/scenes/scene_error.hpp"
#include "roughsphere/scenes/toml_reader.hpp"
#include "roughsphere/scenes/toml_subset.hpp"
#include "scene_test_support.hpp"

namespace {

using roughsphere::scenes::TomlDocument;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TomlDocument toml11(const std::string& text) {
  return roughsphere::scenes::index_toml11_lines(roughsphere::datasets::parse_toml_text(text, "t.toml"), text);
}

// Same values (toml11's operator==, types included: 1 and 1.0 differ) and the same line for
// every value.
void check_same_lines(const toml::value& a, const TomlDocument& da, const toml::value& b, const TomlDocument& db,
                      const std::string& where) {
  INFO(where);
  REQUIRE(a.type() == b.type());
  CHECK(da.line_of(a) == db.line_of(b));
  if (a.is_array()) {
    REQUIRE(a.as_array().size() == b.as_array().size());
    for (std::size_t i = 0; i < a.as_array().size(); ++i)
      check_same_lines(a.as_array()[i], da, b.as_array()[i], db, where + "[" + std::to_string(i) + "]");
  }
  if (a.is_table()) {
    REQUIRE(a.as_table().size() == b.as_table().size());
    for (const auto& [key, v] : a.as_table()) {
      REQUIRE(b.as_table().count(key) == 1);
      check_same_lines(v, da, b.as_table().at(key), db, where + "." + key);
    }
  }
}

TomlDocument subset_same_as_toml11(const std::string& text) {
  auto doc = roughsphere::scenes::parse_toml_subset(text);
  REQUIRE(doc.has_value());
  const TomlDocument reference = toml11(text);
  CHECK(doc->root == reference.root);
  CHECK(doc->root_line == reference.root_line);
  check_same_lines(doc->root, *doc, reference.root, reference, "(root)");
  return std::move(*doc);
}

}  // namespace

TEST_CASE("toml subset: every value kind reads as toml11 reads it") {
  const std::string text =
      "s = \"6.35mm\"\n"
      "i = 42\n"
      "neg = -7\n"
      "plus = +3\n"
      "f = 0.05\n"
      "e = -2.5e-3\n"
      "E = 1E6\n"
      "yes = true\n"
      "no = false\n"
      "names = [\"a_L\", \"P0\"]\n"
      "empty = []\n"
      "nested = [[1, 2], [3]]\n"
      "point = { c1 = \"6.27GPa\", c2 = -0.23 }\n"
      "none = {}\n"
      "[steel]\n"
      "E = \"210GPa\"\n"
      "[[contact]]\n"
      "load = \"1N\"\n"
      "[[contact]]\n"
      "load = \"2N\"\n";
  const TomlDocument doc = subset_same_as_toml11(text);
  const toml::value& r = doc.root;
  CHECK(r.at("s").as_string().str == "6.35mm");
  CHECK(r.at("i").as_integer() == 42);
  CHECK(r.at("neg").as_integer() == -7);
  CHECK(r.at("plus").as_integer() == 3);
  CHECK(r.at("f").as_floating() == 0.05);
  CHECK(r.at("e").as_floating() == -2.5e-3);
  CHECK(r.at("E").as_floating() == 1e6);
  CHECK(r.at("yes").as_boolean());
  CHECK_FALSE(r.at("no").as_boolean());
  CHECK(r.at("names").as_array().size() == 2);
  CHECK(r.at("nested").as_array()[0].as_array()[1].as_integer() == 2);
  CHECK(r.at("point").at("c2").as_floating() == -0.23);
  CHECK(r.at("steel").at("E").as_string().str == "210GPa");
  REQUIRE(r.at("contact").as_array().size() == 2);
  // Lines by construction: the 17th and 19th lines are the [[contact]] headers.
  CHECK(doc.line_of(r.at("contact").as_array()[0]) == 17);
  CHECK(doc.line_of(r.at("contact").as_array()[1]) == 19);
  CHECK(doc.line_of(r.at("contact").as_array()[1].at("load")) == 20);
}

TEST_CASE("toml subset: comments, blank lines, CRLF and arrays over several lines") {
  const std::string text =
      "# a scene\n"
      "\n"
      "tolerance = 0.05   # relative\r\n"
      "outputs = [  # the outputs\n"
      "  \"a_L\",\n"
      "\n"
      "  \"kappa\",  # trailing comma next\n"
      "]\n"
      "\t# indented comment\n"
      "name = \"a # not a comment\"\n";
  const TomlDocument doc = subset_same_as_toml11(text);
  CHECK(doc.root.at("name").as_string().str == "a # not a comment");
  CHECK(doc.line_of(doc.root.at("tolerance")) == 3);
  CHECK(doc.line_of(doc.root.at("outputs").as_array()[1]) == 7);
  CHECK(doc.line_of(doc.root.at("name")) == 10);
}

TEST_CASE("toml subset: a string with escapes") {
  const std::string text = "s = \"tab\\tquote\\\" back\\\\ e\\u00E9 smile\\U0001F600 nl\\n\"\n";
  const TomlDocument doc = subset_same_as_toml11(text);
  // U+00E9 is C3 A9 in UTF-8, U+1F600 is F0 9F 98 80 (RFC 3629).
  CHECK(doc.root.at("s").as_string().str == "tab\tquote\" back\\ e\xC3\xA9 smile\xF0\x9F\x98\x80 nl\n");
}

TEST_CASE("toml subset: errors and TOML outside the subset go to toml11") {
  using roughsphere::scenes::parse_toml_subset;
  // Errors: toml11 gives the message, as before this reader existed.
  CHECK_FALSE(parse_toml_subset("a = 1\na = 2\n"));          // a duplicate key
  CHECK_FALSE(parse_toml_subset("a = 1\nb = \nc = 2\n"));    // no value
  CHECK_FALSE(parse_toml_subset("a = \"open\n"));            // an unterminated string
  CHECK_FALSE(parse_toml_subset("a = 01\n"));                // a leading zero
  CHECK_FALSE(parse_toml_subset("a = 1 2\n"));               // two values
  CHECK_FALSE(parse_toml_subset("a = { b = 1, }\n"));        // a trailing comma in an inline table
  CHECK_FALSE(parse_toml_subset("[t]\nx = 1\n[t]\ny = 2\n"));  // a table defined twice
  CHECK_FALSE(parse_toml_subset("a = \"\\ud800\"\n"));       // a surrogate is not a character
  // Valid TOML outside the subset: toml11 reads it.
  for (const std::string text : {"a.b = 1\n", "\"q k\" = 1\n", "a = 'literal'\n", "a = \"\"\"multi\"\"\"\n",
                                 "a = 0x10\n", "a = 1_000\n", "a = inf\n", "a = 1979-05-27\n", "a = [1, \"x\"]\n",
                                 "[a.b]\nc = 1\n"}) {
    INFO(text);
    CHECK_FALSE(parse_toml_subset(text));
  }
}

TEST_CASE("toml subset: a duplicate key and a bad line are refused with their line") {
  roughsphere::test::TempDir dir;
  const std::string path = (dir / "bad.toml").string();
  roughsphere::test::write_text(path, "tolerance = 0.05\noutputs = [\"a_L\"]\ntolerance = 0.1\n");
  try {
    roughsphere::scenes::parse_toml_file(path);
    FAIL("a duplicate key was accepted");
  } catch (const roughsphere::scenes::SceneError& e) {
    CHECK(e.line() == 3);
    CHECK(e.key() == "(syntax)");
  }
  roughsphere::test::write_text(path, "tolerance = 0.05\n\noutputs = [\"a_L\"\nx = 1\n");
  try {
    roughsphere::scenes::parse_toml_file(path);
    FAIL("an unclosed array was accepted");
  } catch (const roughsphere::scenes::SceneError& e) {
    CHECK(e.line() == 4);
    CHECK(e.key() == "(syntax)");
  }
}

TEST_CASE("toml subset: the shipped files and a scene of 10^4 contacts read as toml11 reads them") {
  for (const std::string name : {"materials.toml", "examples/bearing-ball.toml", "examples/thermal-joint.toml",
                                 "examples/light-load-probe.toml"}) {
    INFO(name);
    subset_same_as_toml11(read_text(roughsphere::test::shipped(name)));
  }
  // The bench's scene shape (bench/bench_scene_read.cpp), plus inline tables and a sweep.
  std::string text = "description = \"generated\"\ntolerance = 0.05\noutputs = [\"a_L\", \"P0\"]\n";
  for (std::size_t i = 0; i < 10000; ++i)
    text += "\n[[contact]]\nname = \"c" + std::to_string(i) + "\"\nsphere = { E = \"210GPa\", nu = 0.3 }\n" +
            "flat = \"AISI_304\"\nradius = \"" + std::to_string(1 + i % 20) + "mm\"\nsphere_roughness = \"0.1um\"\n" +
            "flat_roughness = \"" + std::to_string(0.2 + 0.01 * double(i % 50)) + "um\"\n" +
            (i % 2 ? "loads = [\"10N\", \"100N\"]\n" : "load_sweep = { from = \"1N\", to = \"1kN\", count = 7 }\n");
  subset_same_as_toml11(text);
}

TEST_CASE("toml subset: a scene outside the subset is read by toml11, with the right lines") {
  // 'literal' strings are TOML but not in the subset: the whole file goes to toml11, whose lines
  // are indexed from its regions. Lines by construction: the second [[contact]] header is line 12,
  // and its missing load is reported at the table's line.
  const std::string text =
      "tolerance = 0.05\noutputs = ['a_L']\n"
      "[[contact]]\nsphere = 'bearing_steel'\nflat = \"AISI_304\"\nradius = \"5mm\"\n"
      "sphere_roughness = \"0.1um\"\nflat_roughness = \"0.2um\"\nload = \"10N\"\n\n\n"
      "[[contact]]\nsphere = 'bearing_steel'\nflat = \"AISI_304\"\nradius = \"5mm\"\n"
      "sphere_roughness = \"0.1um\"\nflat_roughness = \"0.2um\"\n";
  CHECK_FALSE(roughsphere::scenes::parse_toml_subset(text));
  roughsphere::test::TempDir dir;
  const std::string path = (dir / "literal.toml").string();
  roughsphere::test::write_text(path, text);
  try {
    roughsphere::scenes::read_scene(path, roughsphere::test::shipped_materials());
    FAIL("a contact without a load was accepted");
  } catch (const roughsphere::scenes::SceneError& e) {
    CHECK(e.line() == 12);
    CHECK(e.key() == "contact[1].load");
  }
  roughsphere::test::write_text(path, text + "load = \"20N\"\n");
  const auto scene = roughsphere::scenes::read_scene(path, roughsphere::test::shipped_materials());
  REQUIRE(scene.contacts.size() == 2);
  CHECK(scene.contacts[0].line == 3);
  CHECK(scene.contacts[1].line == 12);
}
