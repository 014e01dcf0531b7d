#include "roughsphere/scenes/scene.hpp"

#include <cmath>
#include <limits>

#include "roughsphere/model/input_limits.hpp"
#include "roughsphere/model/invalid_input.hpp"
#include "roughsphere/scenes/toml_reader.hpp"

namespace roughsphere::scenes {

std::size_t Scene::cases() const {
  std::size_t n = 0;
  for (const auto& c : contacts) n += c.loads_N.size();
  return n;
}

namespace {

using units::Dimension;

double read_tolerance(const TableReader& r) {
  const double tol = r.number("tolerance");
  if (!(tol >= smallest_tolerance && tol < 1.0))
    r.fail("tolerance", r.at("tolerance"),
           "relative tolerance " + std::to_string(tol) +
               " cannot be met: no model is more accurate than the full model's finest setting, 1e-6 "
               "(allowed: 1e-6 <= tolerance < 1)");
  return tol;
}

OutputSet read_outputs(const TableReader& r) {
  const toml::value& v = r.at("outputs");
  if (!v.is_array() || v.as_array().empty()) r.fail("outputs", v, "expected a non-empty array of names (" + output_names() + ")");
  OutputSet s;
  for (const toml::value& e : v.as_array()) {
    if (!e.is_string()) r.fail("outputs", e, "expected a name (" + output_names() + ")");
    const auto o = output_from_name(e.as_string().str);
    if (!o) r.fail("outputs", e, "unknown output '" + e.as_string().str + "' (known: " + output_names() + ")");
    s.add(*o);
  }
  return s;
}

struct Body {
  ElasticMaterial elastic;
  const Material* entry = nullptr;  ///< null when given by value
};

Body read_body(const TableReader& r, const std::string& key, const MaterialTable& materials) {
  const toml::value& v = r.at(key);
  Body b;
  if (v.is_string()) {
    b.entry = materials.find(v.as_string().str);
    if (!b.entry)
      r.fail(key, v, "unknown material '" + v.as_string().str + "' (in " + materials.file + ": " + materials.names() + ")");
    b.elastic = b.entry->elastic;
  } else if (v.is_table()) {
    const TableReader m(v, r.doc(), r.file(), r.key_path(key));
    m.allow_only({"E", "nu"});
    b.elastic.E_Pa = m.quantity("E", Dimension::pressure);
    b.elastic.nu = m.number("nu");
    if (!(b.elastic.E_Pa > 0.0)) m.fail("E", m.at("E"), "must be > 0 Pa");
    if (!(b.elastic.nu > -1.0 && b.elastic.nu < 0.5)) m.fail("nu", m.at("nu"), "must be in (-1, 0.5)");
  } else {
    r.fail(key, v, "expected a material name or { E = \"...GPa\", nu = ... }");
  }
  return b;
}

std::vector<double> read_loads(const TableReader& r) {
  const int given = int(r.has("load")) + int(r.has("loads")) + int(r.has("load_sweep"));
  if (given == 0) r.fail_here("load", "missing: give load = \"100N\", loads = [...] or load_sweep = { from, to, count }");
  if (given > 1) r.fail_here("load", "give only one of load, loads and load_sweep");
  std::vector<double> loads;
  if (r.has("load")) {
    loads.push_back(r.quantity("load", Dimension::force));
  } else if (r.has("loads")) {
    const toml::value& v = r.at("loads");
    if (!v.is_array() || v.as_array().empty()) r.fail("loads", v, "expected a non-empty array of forces");
    for (const toml::value& e : v.as_array()) loads.push_back(r.quantity_of(e, "loads", Dimension::force));
  } else {
    const toml::value& v = r.at("load_sweep");
    if (!v.is_table()) r.fail("load_sweep", v, "expected { from = \"1N\", to = \"1kN\", count = N }");
    const TableReader s(v, r.doc(), r.file(), r.key_path("load_sweep"));
    s.allow_only({"from", "to", "count"});
    const double from = s.quantity("from", Dimension::force), to = s.quantity("to", Dimension::force);
    const toml::value& cv = s.at("count");
    if (!cv.is_integer() || cv.as_integer() < 2 || cv.as_integer() > 100000)
      s.fail("count", cv, "expected an integer in [2, 100000]");
    if (!(from > 0.0 && to > from)) s.fail("to", s.at("to"), "need 0 < from < to");
    const auto n = static_cast<int>(cv.as_integer());
    // Logarithmic spacing: contacts span decades of load.
    for (int i = 0; i < n; ++i) loads.push_back(from * std::pow(to / from, double(i) / (n - 1)));
  }
  for (std::size_t i = 0; i < loads.size(); ++i) {
    if (loads[i] > 0.0) continue;
    if (r.has("load")) r.fail("load", r.at("load"), "load_N = " + std::to_string(loads[i]) + " N: must be > 0 N");
    r.fail("loads", r.at("loads").as_array()[i], "load_N = " + std::to_string(loads[i]) + " N: must be > 0 N");
  }
  return loads;
}

/// The model's parameter names, as the scene spells them.
std::string scene_key_for(const std::string& parameter) {
  if (parameter == "load_N") return "load";
  if (parameter == "rho_m") return "radius";
  if (parameter == "sigma_m") return "flat_roughness";
  if (parameter == "slope") return "flat_slope";
  if (parameter == "Eprime_Pa") return "sphere";
  if (parameter == "c1_Pa") return "microhardness.c1";
  if (parameter == "c2") return "microhardness.c2";
  return parameter;
}

SceneContact read_contact(const toml::value& v, std::size_t index, const std::string& file,
                          const MaterialTable& materials, double global_tol, bool has_global_tol,
                          const OutputSet& global_outputs, const TomlDocument& doc) {
  const TableReader r(v, doc, file, "contact[" + std::to_string(index) + "]");
  r.allow_only({"name", "sphere", "flat", "radius", "flat_radius", "sphere_roughness", "flat_roughness",
                "sphere_slope", "flat_slope", "microhardness", "load", "loads", "load_sweep", "tolerance",
                "outputs"});
  SceneContact c;
  c.line = r.line();
  c.name = r.has("name") ? r.string("name") : "contact " + std::to_string(index);
  const Body sphere = read_body(r, "sphere", materials), flat = read_body(r, "flat", materials);
  c.sphere_material = sphere.entry ? sphere.entry->name : "(by value)";
  c.flat_material = flat.entry ? flat.entry->name : "(by value)";
  c.contact.Eprime_Pa = effective_modulus_Pa(sphere.elastic, flat.elastic);

  const double R1 = r.quantity("radius", Dimension::length);
  if (!(R1 > 0.0)) r.fail("radius", r.at("radius"), "must be > 0 m");
  double R2 = std::numeric_limits<double>::infinity();
  if (r.has("flat_radius")) {
    R2 = r.quantity("flat_radius", Dimension::length);
    if (!(R2 > 0.0)) r.fail("flat_radius", r.at("flat_radius"), "must be > 0 m (omit it for a flat)");
  }
  c.contact.rho_m = effective_radius_m(R1, R2);

  auto surface = [&](const std::string& which, double& sigma, double& slope) {
    const std::string rk = which + "_roughness", sk = which + "_slope";
    sigma = r.quantity(rk, Dimension::length);
    if (!(sigma >= 0.0)) r.fail(rk, r.at(rk), "must be >= 0 m");
    if (r.has(sk)) {
      slope = r.number(sk);
      if (!(slope >= 0.0 && slope < 10.0)) r.fail(sk, r.at(sk), "must be in [0, 10) (a mean absolute slope)");
      if (sigma > 0.0 && slope == 0.0) r.fail(sk, r.at(sk), "must be > 0 for a rough surface");
    } else {
      slope = sigma > 0.0 ? lambert_fletcher_slope(sigma) : 0.0;
    }
  };
  double s1 = 0, m1 = 0, s2 = 0, m2 = 0;
  surface("sphere", s1, m1);
  surface("flat", s2, m2);
  c.contact.sigma_m = root_sum_square(s1, s2);
  c.contact.slope = root_sum_square(m1, m2);

  if (r.has("microhardness")) {
    const toml::value& hv = r.at("microhardness");
    if (!hv.is_table()) r.fail("microhardness", hv, "expected { c1 = \"6.27GPa\", c2 = -0.23 }");
    const TableReader h(hv, r.doc(), file, r.key_path("microhardness"));
    h.allow_only({"c1", "c2"});
    c.hardness = {h.quantity("c1", Dimension::pressure), h.number("c2")};
    if (!(c.hardness.c1_Pa > 0.0)) h.fail("c1", h.at("c1"), "must be > 0 Pa");
    if (!(c.hardness.c2 > -1.0 && c.hardness.c2 <= 0.0)) h.fail("c2", h.at("c2"), "must be in (-1, 0]");
    c.hardness_source = "scene";
  } else if (flat.entry && flat.entry->microhardness) {
    // The model's plastic asperities are the rough flat's: its table entry is the default.
    c.hardness = *flat.entry->microhardness;
    c.hardness_source = flat.entry->name + ": " + flat.entry->microhardness_source;
  } else if (c.contact.sigma_m > 0.0) {
    r.fail_here("microhardness", "missing: the flat's material has no c1, c2 in the table; give microhardness = { c1 = \"...GPa\", c2 = ... }");
  }

  c.loads_N = read_loads(r);
  if (r.has("tolerance")) {
    c.tolerance = read_tolerance(r);
  } else if (has_global_tol) {
    c.tolerance = global_tol;
  } else {
    r.fail_here("tolerance", "missing: give tolerance here or at the top of the file");
  }
  if (r.has("outputs")) {
    c.outputs = read_outputs(r);
  } else if (!global_outputs.empty()) {
    c.outputs = global_outputs;
  } else {
    r.fail_here("outputs", "missing: give outputs here or at the top of the file (" + output_names() + ")");
  }

  // The model's own checks, for every load, now: nothing runs on a scene that would fail later.
  // The plastic law does not depend on the load: it is checked once (its construction solves for
  // lambda*; per load, reading 30 contacts of 100 000 loads took 0.65 s instead of 0.42 s).
  bool law_checked = false;
  for (double F : c.loads_N) {
    ContactParameters p = c.contact;
    p.load_N = F;
    try {
      validate(p);
      if (p.sigma_m > 0.0 && !law_checked) CmyPlasticLaw law(p, c.hardness);
      law_checked = true;
    } catch (const InvalidInput& e) {
      const std::string key = scene_key_for(e.parameter());
      const toml::value* where = &v;
      const std::string top = key.substr(0, key.find('.'));
      if (r.has(top)) where = &r.at(top);
      r.fail(key, *where, e.what());
    }
  }
  return c;
}

}  // namespace

Scene read_scene(const std::string& path, const MaterialTable& materials) {
  const TomlDocument doc = parse_toml_file(path);
  const TableReader r(doc.root, doc, path, "");
  r.allow_only({"description", "tolerance", "outputs", "contact"});
  const bool has_tol = r.has("tolerance");
  const double tol = has_tol ? read_tolerance(r) : 0.0;
  const OutputSet outputs = r.has("outputs") ? read_outputs(r) : OutputSet{};
  if (!r.has("contact")) throw SceneError(path, 1, "contact", "missing: a scene needs at least one [[contact]]");
  const toml::value& cv = r.at("contact");
  if (!cv.is_array()) r.fail("contact", cv, "expected [[contact]] tables");
  // The limit first, before any contact is read (each contact's loads are counted below).
  limits::require_within(limits::Kind::contacts, cv.as_array().size(),
                         "reading and serving the " + std::to_string(cv.as_array().size()) + " contacts of " + path);
  Scene s;
  s.file = path;
  std::size_t i = 0;
  for (const toml::value& c : cv.as_array()) {
    if (!c.is_table()) r.fail("contact", c, "expected [[contact]] tables");
    s.contacts.push_back(read_contact(c, i++, path, materials, tol, has_tol, outputs, doc));
  }
  if (s.contacts.empty()) r.fail("contact", cv, "no contacts");
  limits::require_within(limits::Kind::contacts, s.cases(),
                         "serving the " + std::to_string(s.cases()) + " contact cases (contacts x loads) of " + path);
  return s;
}

}  // namespace roughsphere::scenes
