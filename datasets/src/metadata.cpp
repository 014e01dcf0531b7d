#include "roughsphere/datasets/metadata.hpp"

#include <fstream>
#include <cstring>
#include <cerrno>
#include <array>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <chrono>
#include <fstream>
#include <iterator>
#include <sstream>
#include <toml.hpp>

#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/file_digest.hpp"
#include "roughsphere/datasets/metadata_uncertainty.hpp"
#include "roughsphere/datasets/input_file.hpp"
#include "roughsphere/datasets/number_format.hpp"
#include "roughsphere/datasets/toml_text.hpp"
#include "roughsphere/model/parameter_ranges.hpp"
#include "roughsphere/units/units.hpp"

namespace roughsphere::datasets {
namespace {

using units::Dimension;

struct KeySpec {
  const char* key;
  bool required;
  const char* expects;  // for the message about a missing or mistyped key
};
constexpr std::array<KeySpec, 19> keys{{
    {"name", true, "a set name (letters, digits, '.', '_', '-')"},
    {"title", true, "a one-line description"},
    {"source", true, "a citation and DOI, or generator name, version and seed"},
    {"synthetic", true, "true or false"},
    {"materials", true, "a string such as \"steel sphere / copper plate\""},
    {"E1", true, "Young's modulus of the sphere, e.g. \"207 GPa\"; or give Eprime instead of E1, nu1, E2, nu2"},
    {"nu1", true, "Poisson's ratio of the sphere, e.g. 0.3"},
    {"E2", true, "Young's modulus of the plate, e.g. \"119 GPa\""},
    {"nu2", true, "Poisson's ratio of the plate, e.g. 0.33"},
    {"Eprime", false, "the effective modulus E', e.g. \"112 GPa\" (instead of E1, nu1, E2, nu2)"},
    {"rho", true, "effective radius of curvature (the sphere's radius on a flat), e.g. \"12.7 mm\""},
    {"sigma", true, "effective RMS roughness, e.g. \"1.2 um\""},
    {"m", true, "effective asperity slope (dimensionless); Lambert-Fletcher: 0.076 (sigma/1um)^0.52"},
    {"c1", false, "microhardness coefficient, e.g. \"6.27 GPa\""},
    {"c2", false, "microhardness exponent, e.g. -0.23"},
    {"H_mic", false, "effective microhardness, e.g. \"2.5 GPa\""},
    {"mu", false, "Greenwood-Tripp's mu (dimensionless)"},
    {"digitized", false, "the figure or table the points were read from"},
    {"notes", false, "free text"},
}};

const KeySpec* find_key(const std::string& k) {
  for (const auto& s : keys)
    if (k == s.key) return &s;
  return nullptr;
}

std::string key_list() {
  std::string s;
  for (const auto& k : keys) s += (s.empty() ? "" : ", ") + std::string(k.key);
  return s + ", [webplotdigitizer], [import], [uncertainty]";
}

class Reader {
 public:
  Reader(const toml::value& root, std::string file) : root_(root), file_(std::move(file)) {}

  std::size_t line_of(const toml::value& v) const { return v.location().line(); }

  const toml::value* get(const char* key) const {
    const auto& table = root_.as_table();
    const auto it = table.find(key);
    if (it == table.end()) {
      const KeySpec* spec = find_key(key);
      if (spec && spec->required)
        throw DataError(file_, 0, "missing required attribute '" + std::string(key) + "' (" +
                                      spec->expects + ")");
      return nullptr;
    }
    return &it->second;
  }

  [[noreturn]] void type_error(const char* key, const toml::value& v) const {
    throw DataError(file_, line_of(v), "'" + std::string(key) + "' must be " + find_key(key)->expects);
  }

  std::string text(const char* key) const {
    const toml::value* v = get(key);
    if (!v) return {};
    if (!v->is_string()) type_error(key, *v);
    return v->as_string().str;
  }

  bool boolean(const char* key) const {
    const toml::value* v = get(key);
    if (!v->is_boolean()) type_error(key, *v);
    return v->as_boolean();
  }

  std::optional<double> quantity(const char* key, Dimension d) const {
    const toml::value* v = get(key);
    if (!v) return std::nullopt;
    double x = 0.0;
    if (v->is_floating()) {
      x = v->as_floating();
    } else if (v->is_integer()) {
      x = static_cast<double>(v->as_integer());
    } else if (v->is_string()) {
      try {
        x = units::parse_quantity(v->as_string().str, d);
      } catch (const units::UnitError& e) {
        throw DataError(file_, line_of(*v), "'" + std::string(key) + "': " + e.what());
      }
    } else {
      type_error(key, *v);
    }
    if (!std::isfinite(x)) throw DataError(file_, line_of(*v), "'" + std::string(key) + "' is not finite");
    return x;
  }

  // Range checks here, where the line is known; validate() repeats them as a backstop.
  void require(bool ok, const char* key, const std::string& message) const {
    if (!ok) throw DataError(file_, line_of(*get(key)), "'" + std::string(key) + "' " + message);
  }
  /// Against the one table the model checks too (parameter_ranges.hpp), named as the file writes it.
  void within(const ranges::Range& range, double value, const char* key) const {
    if (auto message = ranges::check(range, value, key)) throw DataError(file_, line_of(*get(key)), *message);
  }

 private:
  const toml::value& root_;
  std::string file_;
};

// The [import] table of an exported set: every key, each once, strings but the byte count.
ImportProvenance read_import_table(const toml::value& t, const std::string& file) {
  const std::size_t line = t.location().line();
  if (!t.is_table()) throw DataError(file, line, "[import] must be a table (the provenance an export wrote)");
  ImportProvenance p;
  struct Field {
    const char* key;
    std::string ImportProvenance::*text;
  };
  const Field fields[] = {{"utc", &ImportProvenance::imported_utc},
                          {"roughsphere_version", &ImportProvenance::roughsphere_version},
                          {"roughsphere_commit", &ImportProvenance::roughsphere_commit},
                          {"source_file", &ImportProvenance::source_file},
                          {"source_file_sha256", &ImportProvenance::source_file_sha256},
                          {"source_units", &ImportProvenance::source_units}};
  const auto& tab = t.as_table();
  for (const auto& [k, v] : tab) {
    bool known = k == "source_file_bytes";
    for (const Field& f : fields) known = known || k == f.key;
    if (!known)
      throw DataError(file, v.location().line(),
                      "unknown key '" + k + "' in [import] (known: utc, roughsphere_version, "
                      "roughsphere_commit, source_file, source_file_bytes, source_file_sha256, source_units)");
  }
  for (const Field& f : fields) {
    const auto it = tab.find(f.key);
    if (it == tab.end()) throw DataError(file, line, std::string("[import] has no '") + f.key + "'");
    if (!it->second.is_string())
      throw DataError(file, it->second.location().line(), std::string("import.") + f.key + " must be a string");
    p.*f.text = it->second.as_string().str;
  }
  const auto b = tab.find("source_file_bytes");
  if (b == tab.end()) throw DataError(file, line, "[import] has no 'source_file_bytes'");
  if (!b->second.is_integer() || b->second.as_integer() < 0)
    throw DataError(file, b->second.location().line(), "import.source_file_bytes must be an integer >= 0");
  p.source_file_bytes = static_cast<double>(b->second.as_integer());
  return p;
}

void read_root(const toml::value& root, ImportMetadata& meta);

}  // namespace

std::string utc_now_iso8601() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

ImportProvenance provenance_of_import(const std::filesystem::path& csv, const PointTable& points,
                                      const ImportTool& tool) {
  ImportProvenance p;
  p.imported_utc = tool.utc.empty() ? utc_now_iso8601() : tool.utc;
  p.roughsphere_version = tool.roughsphere_version.empty() ? "unknown" : tool.roughsphere_version;
  p.roughsphere_commit = tool.roughsphere_commit.empty() ? "unknown" : tool.roughsphere_commit;
  p.source_file = csv.filename().string();
  const FileDigest d = digest_file(csv);
  p.source_file_bytes = static_cast<double>(d.bytes);
  p.source_file_sha256 = d.sha256;
  p.source_units = points.units_as_written;
  return p;
}

ImportMetadata read_metadata_toml(const std::filesystem::path& path) {
  ImportMetadata meta;
  meta.file = path.string();
  const std::string& file = meta.file;
  const std::string text = read_input_file(path);
  toml::value root;
  try {
    root = parse_toml_text(text, file);
  } catch (const TomlTextError& e) {
    const bool other = e.kind() == TomlTextError::Kind::other;
    throw DataError(file, e.line(), (other ? "cannot read TOML: " : "") + std::string(e.what()));
  }
  read_root(root, meta);
  meta.root = root;
  return meta;
}

namespace {

// The attributes of one set from a parsed metadata file (or from a wide export's per-dataset
// merge of it); fills meta.set, name_line, webplotdigitizer.
void read_root(const toml::value& root, ImportMetadata& meta) {
  const std::string& file = meta.file;
  for (const auto& [k, v] : root.as_table()) {
    if (k == "webplotdigitizer" || k == "import" || k == "uncertainty") continue;
    if (!find_key(k))
      throw DataError(file, v.location().line(), "unknown key '" + k + "' (known: " + key_list() + ")");
  }

  const Reader r(root, file);
  DataSet& s = meta.set;
  s.name = r.text("name");
  meta.name_line = r.line_of(*r.get("name"));
  r.require(is_valid_set_name(s.name), "name",
            "= '" + s.name + "' is not a valid set name (1 to 100 of A-Z a-z 0-9 . _ -)");
  s.title = r.text("title");
  r.require(!s.title.empty(), "title", "is empty");
  s.source = r.text("source");
  r.require(!s.source.empty(), "source", "is empty");
  s.synthetic = r.boolean("synthetic");
  s.materials = r.text("materials");

  // E' directly, or the bodies' E1, nu1, E2, nu2 (all four), or both (then they must agree within
  // 1 %, eprime_consistency_tolerance; E' is the one used).
  s.Eprime_Pa = r.quantity("Eprime", Dimension::pressure);
  if (s.Eprime_Pa) r.within(ranges::Eprime_Pa, *s.Eprime_Pa, "Eprime");
  const auto& tab = root.as_table();
  const bool any_body = tab.count("E1") || tab.count("nu1") || tab.count("E2") || tab.count("nu2");
  if (!s.Eprime_Pa || any_body) {
    if (s.Eprime_Pa)
      for (const char* k : {"E1", "nu1", "E2", "nu2"})
        if (!tab.count(k))
          throw DataError(file, 0, std::string("'") + k + "' is missing: with Eprime, give all of E1, "
                                   "nu1, E2, nu2 or none of them");
    s.E1_Pa = *r.quantity("E1", Dimension::pressure);
    r.within(ranges::E_Pa, s.E1_Pa, "E1");
    s.nu1 = *r.quantity("nu1", Dimension::dimensionless);
    r.within(ranges::nu, s.nu1, "nu1");
    s.E2_Pa = *r.quantity("E2", Dimension::pressure);
    r.within(ranges::E_Pa, s.E2_Pa, "E2");
    s.nu2 = *r.quantity("nu2", Dimension::dimensionless);
    r.within(ranges::nu, s.nu2, "nu2");
  }
  if (s.Eprime_Pa && any_body) {
    const auto problems = validation_errors(s);
    for (const std::string& p : problems)
      if (p.rfind("Eprime_Pa", 0) == 0) r.require(false, "Eprime", "= " + p.substr(p.find('=') + 2));
  }
  s.rho_m = *r.quantity("rho", Dimension::length);
  r.within(ranges::rho_m, s.rho_m, "rho");
  s.sigma_m = *r.quantity("sigma", Dimension::length);
  r.within(ranges::sigma_m, s.sigma_m, "sigma");
  r.require(s.sigma_m == 0 || s.sigma_m < s.rho_m, "sigma",
            "must be smaller than rho: the roughness must be much smaller than the radius");
  s.slope = *r.quantity("m", Dimension::dimensionless);
  if (s.sigma_m > 0) r.within(ranges::slope, s.slope, "m");
  s.c1_Pa = r.quantity("c1", Dimension::pressure);
  s.c2 = r.quantity("c2", Dimension::dimensionless);
  if (s.c1_Pa) r.within(ranges::c1_Pa, *s.c1_Pa, "c1");
  if (s.c2) r.within(ranges::c2, *s.c2, "c2");
  if (s.c1_Pa.has_value() != s.c2.has_value())
    r.require(false, s.c1_Pa ? "c1" : "c2", "needs its partner: give both c1 and c2, or neither");
  s.H_mic_Pa = r.quantity("H_mic", Dimension::pressure);
  if (s.H_mic_Pa) r.within(ranges::H_mic_Pa, *s.H_mic_Pa, "H_mic");
  s.mu = r.quantity("mu", Dimension::dimensionless);
  if (s.mu) r.within(ranges::mu, *s.mu, "mu");
  s.digitized = r.text("digitized");
  s.notes = r.text("notes");

  const auto& table = root.as_table();
  if (const auto it = table.find("uncertainty"); it != table.end()) {
    const InputUncertainties read = read_uncertainty_table(it->second, file);  // metadata_uncertainty.cpp
    // An absolute uncertainty not below its value is refused here, with its line (the load's,
    // against the smallest load, when the points are read: dataset.cpp's validation).
    const std::map<std::string, double> nominal = nominal_values_SI(s);
    for (const auto& [key, u] : read.u)
      for (const std::string& problem : uncertainty_value_errors({{key, u}}, nominal))
        throw DataError(file, read.line.at(key), problem);
    s.input_uncertainty = read.u;
  }
  if (const auto it = table.find("webplotdigitizer"); it != table.end()) {
    const toml::value& w = it->second;
    const std::size_t line = w.location().line();
    if (!w.is_table())
      throw DataError(file, line, "[webplotdigitizer] must be a table with x and y");
    WebPlotDigitizerAxes axes;
    axes.line = line;
    for (const auto& [k, v] : w.as_table()) {
      if (k == "sets") {
        // Per-dataset attributes of a wide export: [webplotdigitizer.sets."Red"] sigma = "...".
        if (!v.is_table())
          throw DataError(file, v.location().line(), "webplotdigitizer.sets must be a table of tables, "
                                                     "e.g. [webplotdigitizer.sets.\"Red\"]");
        for (const auto& [name, t] : v.as_table()) {
          if (!t.is_table())
            throw DataError(file, t.location().line(), "webplotdigitizer.sets.\"" + name + "\" must be a table of attributes");
          for (const auto& [key, x] : t.as_table())
            if (key == "name" || key == "webplotdigitizer" || key == "import" || !find_key(key))
              throw DataError(file, x.location().line(),
                              "webplotdigitizer.sets.\"" + name + "\": key '" + key + "' cannot be set per dataset "
                              "(any attribute but name can: " + key_list().substr(6) + ")");
          axes.sets[name] = t;
        }
        continue;
      }
      if (k != "x" && k != "y")
        throw DataError(file, v.location().line(), "unknown key '" + k + "' in [webplotdigitizer] (known: x, y, sets)");
      if (!v.is_string())
        throw DataError(file, v.location().line(), "webplotdigitizer." + k +
                                                       " must be a label such as \"load [N]\"");
      (k == "x" ? axes.x : axes.y) = v.as_string().str;
    }
    if (axes.x.empty() || axes.y.empty())
      throw DataError(file, line, "[webplotdigitizer] needs both x and y, e.g. x = \"load [N]\", "
                                  "y = \"contact_radius [mm]\"");
    meta.webplotdigitizer = axes;
  }
  if (const auto it = table.find("import"); it != table.end())
    meta.set.import_provenance = read_import_table(it->second, file);
}

// A valid set-name part from a WebPlotDigitizer dataset name: characters outside
// A-Z a-z 0-9 . _ - become '_'.
std::string name_part(const std::string& dataset) {
  std::string out;
  for (const char c : dataset) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    out += ok ? c : '_';
  }
  return out;
}

}  // namespace

std::vector<DataSet> import_data_sets(const std::filesystem::path& csv, const ImportMetadata& meta,
                                      const ImportTool& tool) {
  if (!meta.webplotdigitizer || !is_webplotdigitizer_wide(csv)) return {import_data_set(csv, meta, tool)};
  const WebPlotDigitizerAxes& axes = *meta.webplotdigitizer;
  const std::vector<NamedPointTable> tables =
      read_webplotdigitizer_wide_csv(csv, axes.x, axes.y, meta.file, axes.line);
  for (const auto& [name, t] : axes.sets) {
    bool found = false;
    for (const auto& d : tables) found = found || d.name == name;
    if (!found) {
      std::string names;
      for (const auto& d : tables) names += (names.empty() ? "" : ", ") + ("'" + d.name + "'");
      throw DataError(meta.file, t.location().line(), "webplotdigitizer.sets.\"" + name + "\": " + csv.string() +
                                                          " has no dataset of that name (it has " + names + ")");
    }
  }
  std::vector<DataSet> sets;
  for (const NamedPointTable& d : tables) {
    ImportMetadata m;
    m.file = meta.file;
    if (const auto it = axes.sets.find(d.name); it != axes.sets.end()) {
      toml::value merged = meta.root;
      for (const auto& [k, v] : it->second.as_table()) merged.as_table()[k] = v;
      read_root(merged, m);
    } else {
      read_root(meta.root, m);
    }
    DataSet s = m.set;
    s.name = meta.set.name + "-" + name_part(d.name);
    s.title += " (WebPlotDigitizer dataset '" + d.name + "')";
    s.load_N = d.points.load_N;
    s.contact_radius_m = d.points.contact_radius_m;
    s.compliance_m = d.points.compliance_m;
    if (!s.import_provenance) {
      s.import_provenance = provenance_of_import(csv, d.points, tool);
      s.import_provenance->source_units += ", dataset '" + d.name + "'";
    }
    validate(s, csv.string() + " with " + meta.file);
    sets.push_back(std::move(s));
  }
  return sets;
}

DataSet import_data_set(const std::filesystem::path& csv, const ImportMetadata& meta,
                        const ImportTool& tool) {
  const PointTable points =
      meta.webplotdigitizer
          ? read_webplotdigitizer_csv(csv, meta.webplotdigitizer->x, meta.webplotdigitizer->y,
                                      meta.file, meta.webplotdigitizer->line)
          : read_points_csv(csv);
  DataSet s = meta.set;
  s.load_N = points.load_N;
  s.contact_radius_m = points.contact_radius_m;
  s.compliance_m = points.compliance_m;
  s.contact_radius_uncertainty_m = points.contact_radius_uncertainty_m;
  s.compliance_uncertainty_m = points.compliance_uncertainty_m;
  if (!s.import_provenance) s.import_provenance = provenance_of_import(csv, points, tool);
  validate(s, csv.string() + " with " + meta.file);
  return s;
}

namespace {
std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        // TOML 1.0: every control character but tab is escaped in a basic string, DEL included.
        if (static_cast<unsigned char>(c) < 0x20 || c == '\x7f') {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

// A TOML float: shortest round-trip digits, with ".0" added where they would read as an integer.
std::string toml_number(double x) {
  std::string s = shortest_repr(x);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}
}  // namespace

std::string to_metadata_toml(const DataSet& s) {
  std::string t = "# Attributes of data set '" + s.name + "' (roughsphere datasets export). Numbers in SI.\n";
  auto line = [&](const char* key, const std::string& value) { t += std::string(key) + " = " + value + "\n"; };
  line("name", toml_string(s.name));
  line("title", toml_string(s.title));
  line("source", toml_string(s.source));
  line("synthetic", s.synthetic ? "true" : "false");
  line("materials", toml_string(s.materials));
  if (s.has_body_moduli()) {
    line("E1", toml_number(s.E1_Pa) + "  # Pa");
    line("nu1", toml_number(s.nu1));
    line("E2", toml_number(s.E2_Pa) + "  # Pa");
    line("nu2", toml_number(s.nu2));
  }
  if (s.Eprime_Pa) line("Eprime", toml_number(*s.Eprime_Pa) + "  # Pa");
  line("rho", toml_number(s.rho_m) + "  # m");
  line("sigma", toml_number(s.sigma_m) + "  # m");
  line("m", toml_number(s.slope));
  if (s.c1_Pa) line("c1", toml_number(*s.c1_Pa) + "  # Pa");
  if (s.c2) line("c2", toml_number(*s.c2));
  if (s.H_mic_Pa) line("H_mic", toml_number(*s.H_mic_Pa) + "  # Pa");
  if (s.mu) line("mu", toml_number(*s.mu));
  if (!s.digitized.empty()) line("digitized", toml_string(s.digitized));
  if (!s.notes.empty()) line("notes", toml_string(s.notes));
  if (const auto& p = s.import_provenance) {
    t += "\n# Recorded by the first `roughsphere datasets import`; a re-import keeps it.\n[import]\n";
    line("utc", toml_string(p->imported_utc));
    line("roughsphere_version", toml_string(p->roughsphere_version));
    line("roughsphere_commit", toml_string(p->roughsphere_commit));
    line("source_file", toml_string(p->source_file));
    line("source_file_bytes", std::to_string(static_cast<unsigned long long>(p->source_file_bytes)));
    line("source_file_sha256", toml_string(p->source_file_sha256));
    line("source_units", toml_string(p->source_units));
  }
  if (s.input_uncertainty) t += to_uncertainty_toml(*s.input_uncertainty);
  return t;
}

}  // namespace roughsphere::datasets
