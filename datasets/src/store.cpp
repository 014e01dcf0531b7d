#include "roughsphere/datasets/store.hpp"

#include <algorithm>
#include <set>

#include "hdf5_io.hpp"
#include "hdf5_superblock.hpp"
#include "hdf5_writer.hpp"
#include "isolated_read.hpp"
#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/metadata_uncertainty.hpp"
#include "roughsphere/datasets/input_file.hpp"
#include "roughsphere/model/input_limits.hpp"
#include "roughsphere/datasets/number_format.hpp"
#include "roughsphere/units/units.hpp"

namespace roughsphere::datasets {
namespace {

using detail::Where;

// Group attributes of a data set: name in the file, and whether it is required.
struct AttributeSpec {
  const char* name;
  bool required;
};
constexpr AttributeSpec group_attributes[] = {
    {"title", true},   {"source", true},    {"synthetic", true}, {"materials", true},
    {"E1_Pa", false},  {"nu1", false},      {"E2_Pa", false},    {"nu2", false},  // or Eprime_Pa
    {"Eprime_Pa", false},
    {"rho_m", true},   {"sigma_m", true},   {"m", true},         {"c1_Pa", false},
    {"c2", false},     {"H_mic_Pa", false}, {"mu", false},       {"digitized", false},
    {"notes", false},  {"input_uncertainty", false},
    // An import's provenance (ImportProvenance): all of these, or none.
    {"import_utc", false}, {"import_roughsphere_version", false},
    {"import_roughsphere_commit", false}, {"import_source_file", false},
    {"import_source_file_bytes", false}, {"import_source_file_sha256", false},
    {"import_source_units", false},
};
constexpr const char* provenance_attributes[] = {
    "import_utc",         "import_roughsphere_version", "import_roughsphere_commit",
    "import_source_file", "import_source_file_bytes",   "import_source_file_sha256",
    "import_source_units"};

// Data sets of a group: name in the file, the dimension of its values, and the field it fills.
struct ArraySpec {
  const char* name;
  units::Dimension dimension;
  std::vector<double> DataSet::*field;
  const char* si_unit;
};
const ArraySpec group_arrays[] = {
    {"load", units::Dimension::force, &DataSet::load_N, "N"},
    {"contact_radius", units::Dimension::length, &DataSet::contact_radius_m, "m"},
    {"compliance", units::Dimension::length, &DataSet::compliance_m, "m"},
    {"contact_radius_uncertainty", units::Dimension::length, &DataSet::contact_radius_uncertainty_m, "m"},
    {"compliance_uncertainty", units::Dimension::length, &DataSet::compliance_uncertainty_m, "m"},
};

bool known_attribute(const std::string& name) {
  return std::any_of(std::begin(group_attributes), std::end(group_attributes),
                     [&](const AttributeSpec& a) { return name == a.name; });
}
bool known_array(const std::string& name) {
  return std::any_of(std::begin(group_arrays), std::end(group_arrays),
                     [&](const ArraySpec& a) { return name == a.name; });
}

std::string accepted_attribute_list() {
  std::string s;
  for (const auto& a : group_attributes) s += (s.empty() ? "" : ", ") + std::string(a.name);
  return s;
}
std::string accepted_array_list() {
  std::string s;
  for (const auto& a : group_arrays) s += (s.empty() ? "" : ", ") + std::string(a.name);
  return s;
}

DataSet read_group(const H5::Group& g, const std::string& name, const std::string& file) {
  const Where where{file, "group '" + name + "'"};
  for (const std::string& a : detail::attribute_names(g))
    if (!known_attribute(a))
      detail::fail(where, "unknown attribute '" + a + "' (known: " + accepted_attribute_list() + ")");
  for (const auto& m : detail::members(g))
    if (m.type != H5O_TYPE_DATASET || !known_array(m.name))
      detail::fail(where, "unknown member '" + m.name + "' (known data sets: " +
                              accepted_array_list() + ")");

  DataSet s;
  s.name = name;
  s.title = detail::read_string_attribute(g, "title", where);
  s.source = detail::read_string_attribute(g, "source", where);
  s.synthetic = detail::read_bool_attribute(g, "synthetic", where);
  s.materials = detail::read_string_attribute(g, "materials", where);
  // E1_Pa, nu1, E2_Pa, nu2 are required unless Eprime_Pa is given; then all four or none.
  if (g.attrExists("Eprime_Pa")) s.Eprime_Pa = detail::read_double_attribute(g, "Eprime_Pa", where);
  const bool any_body = g.attrExists("E1_Pa") || g.attrExists("nu1") || g.attrExists("E2_Pa") ||
                        g.attrExists("nu2");
  if (!s.Eprime_Pa || any_body) {
    s.E1_Pa = detail::read_double_attribute(g, "E1_Pa", where);
    s.nu1 = detail::read_double_attribute(g, "nu1", where);
    s.E2_Pa = detail::read_double_attribute(g, "E2_Pa", where);
    s.nu2 = detail::read_double_attribute(g, "nu2", where);
  }
  s.rho_m = detail::read_double_attribute(g, "rho_m", where);
  s.sigma_m = detail::read_double_attribute(g, "sigma_m", where);
  s.slope = detail::read_double_attribute(g, "m", where);
  auto optional_number = [&](const char* attribute, std::optional<double>& field) {
    if (g.attrExists(attribute)) field = detail::read_double_attribute(g, attribute, where);
  };
  optional_number("c1_Pa", s.c1_Pa);
  optional_number("c2", s.c2);
  optional_number("H_mic_Pa", s.H_mic_Pa);
  optional_number("mu", s.mu);
  if (g.attrExists("digitized")) s.digitized = detail::read_string_attribute(g, "digitized", where);
  if (g.attrExists("notes")) s.notes = detail::read_string_attribute(g, "notes", where);
  {
    int present = 0;
    for (const char* a : provenance_attributes) present += g.attrExists(a) ? 1 : 0;
    if (present > 0) {
      for (const char* a : provenance_attributes)
        if (!g.attrExists(a))
          detail::fail(where, std::string("missing attribute '") + a +
                                  "' (an import's provenance has all of the import_* attributes)");
      ImportProvenance p;
      p.imported_utc = detail::read_string_attribute(g, "import_utc", where);
      p.roughsphere_version = detail::read_string_attribute(g, "import_roughsphere_version", where);
      p.roughsphere_commit = detail::read_string_attribute(g, "import_roughsphere_commit", where);
      p.source_file = detail::read_string_attribute(g, "import_source_file", where);
      p.source_file_bytes = detail::read_double_attribute(g, "import_source_file_bytes", where);
      p.source_file_sha256 = detail::read_string_attribute(g, "import_source_file_sha256", where);
      p.source_units = detail::read_string_attribute(g, "import_source_units", where);
      s.import_provenance = p;
    }
  }
  if (g.attrExists("input_uncertainty"))
    s.input_uncertainty = read_uncertainty_text(
        detail::read_string_attribute(g, "input_uncertainty", where), file, where.object);

  if (!g.nameExists("load")) detail::fail(where, "missing data set 'load'");
  for (const ArraySpec& spec : group_arrays) {
    if (!g.nameExists(spec.name)) continue;
    std::string unit;
    std::vector<double> values = detail::read_double_dataset(g, spec.name, unit, where);
    const Where at{file, where.object + " data set '" + spec.name + "'"};
    if (unit.empty()) detail::fail(at, "attribute 'units' is empty");
    double factor = 1.0;
    try {
      factor = units::unit_factor(unit, spec.dimension);
    } catch (const units::UnitError& e) {
      detail::fail(at, e.what());
    }
    for (double& v : values) v = apply_unit_factor(v, factor);
    s.*(spec.field) = std::move(values);
  }
  validate(s, file);
  return s;
}

void write_group(H5::H5File& f, const DataSet& s) {
  H5::Group g = detail::create_group(f, s.name);
  detail::write_string_attribute(g, "title", s.title);
  detail::write_string_attribute(g, "source", s.source);
  detail::write_bool_attribute(g, "synthetic", s.synthetic);
  detail::write_string_attribute(g, "materials", s.materials);
  if (s.has_body_moduli()) {
    detail::write_double_attribute(g, "E1_Pa", s.E1_Pa);
    detail::write_double_attribute(g, "nu1", s.nu1);
    detail::write_double_attribute(g, "E2_Pa", s.E2_Pa);
    detail::write_double_attribute(g, "nu2", s.nu2);
  }
  if (s.Eprime_Pa) detail::write_double_attribute(g, "Eprime_Pa", *s.Eprime_Pa);
  detail::write_double_attribute(g, "rho_m", s.rho_m);
  detail::write_double_attribute(g, "sigma_m", s.sigma_m);
  detail::write_double_attribute(g, "m", s.slope);
  if (s.c1_Pa) detail::write_double_attribute(g, "c1_Pa", *s.c1_Pa);
  if (s.c2) detail::write_double_attribute(g, "c2", *s.c2);
  if (s.H_mic_Pa) detail::write_double_attribute(g, "H_mic_Pa", *s.H_mic_Pa);
  if (s.mu) detail::write_double_attribute(g, "mu", *s.mu);
  if (!s.digitized.empty()) detail::write_string_attribute(g, "digitized", s.digitized);
  if (!s.notes.empty()) detail::write_string_attribute(g, "notes", s.notes);
  if (const auto& p = s.import_provenance) {
    detail::write_string_attribute(g, "import_utc", p->imported_utc);
    detail::write_string_attribute(g, "import_roughsphere_version", p->roughsphere_version);
    detail::write_string_attribute(g, "import_roughsphere_commit", p->roughsphere_commit);
    detail::write_string_attribute(g, "import_source_file", p->source_file);
    detail::write_double_attribute(g, "import_source_file_bytes", p->source_file_bytes);
    detail::write_string_attribute(g, "import_source_file_sha256", p->source_file_sha256);
    detail::write_string_attribute(g, "import_source_units", p->source_units);
  }
  if (s.input_uncertainty)
    detail::write_string_attribute(g, "input_uncertainty", to_uncertainty_text(*s.input_uncertainty));
  for (const ArraySpec& spec : group_arrays) {
    const std::vector<double>& values = s.*(spec.field);
    if (!values.empty()) detail::write_double_dataset(g, spec.name, values, spec.si_unit);
  }
}

}  // namespace

const DataSet* DataFile::find(std::string_view name) const {
  for (const auto& s : sets)
    if (s.name == name) return &s;
  return nullptr;
}

namespace {
DataFile parse_data_file(const std::string& file, const std::string& bytes) {
  DataFile out;
  out.path = file;
  try {
    const H5::H5File f = detail::open_image(file, bytes);
    const Where root{file, "root group"};
    const std::string schema = detail::read_string_attribute(f, "schema", root);
    if (schema != dataset_schema)
      detail::fail(root, "attribute 'schema' is '" + schema + "', expected '" +
                             std::string(dataset_schema) + "'");
    const double version = detail::read_double_attribute(f, "schema_version", root);
    if (!(version >= 1 && version <= dataset_schema_version))
      detail::fail(root, "schema_version " + std::to_string(version) + " is not supported (this "
                         "build reads 1 to " + std::to_string(dataset_schema_version) + ")");
    for (const std::string& a : detail::attribute_names(f))
      if (a != "schema" && a != "schema_version")
        detail::fail(root, "unknown attribute '" + a + "' (known: schema, schema_version)");
    for (const auto& m : detail::members(f)) {
      if (m.type != H5O_TYPE_GROUP)
        detail::fail(root, "member '" + m.name + "' is not a group (each data set is a group)");
      out.sets.push_back(read_group(f.openGroup(m.name), m.name, file));
    }
  } catch (const H5::Exception& e) {
    throw DataError(file, 0, "HDF5 error while reading (corrupt or truncated file?): " +
                                 detail::hdf5_message(e));
  }
  return out;
}
}  // namespace

DataFile read_data_file(const std::filesystem::path& path, const ReadOptions& options) {
  const std::string file = path.string();
  // Regular files only, bounded by the file-size limit, never blocking on a FIFO.
  const std::string bytes = read_input_file(path);
  detail::check_superblock(file, bytes);  // a damaged superblock: refused at once, no child
  detail::probe_in_child(file, [&] { parse_data_file(file, bytes); }, options, bytes.size());
  DataFile data = parse_data_file(file, bytes);
  // Every command that reads a data file works on its points: the row limit holds for them all.
  std::uint64_t rows = 0;
  for (const DataSet& s : data.sets) rows += s.size();
  limits::require_within(limits::Kind::rows, rows,
                         "working on the " + std::to_string(rows) + " rows (points of all sets) of " + file);
  return data;
}

namespace {
// About what the file takes: the points' values (at most a dozen columns of doubles) and a few
// KiB of attributes per set. Only scales the writer's deadline.
unsigned long long estimated_bytes(const std::vector<DataSet>& sets) {
  unsigned long long bytes = 0;
  for (const DataSet& s : sets) bytes += 4096 + 12 * 8 * static_cast<unsigned long long>(s.size());
  return bytes;
}
}  // namespace

void write_data_file(const std::filesystem::path& path, const std::vector<DataSet>& sets,
                     Overwrite overwrite) {
  const std::string file = path.string();
  std::set<std::string> names;
  for (const DataSet& s : sets) {
    validate(s, file);
    if (!names.insert(s.name).second)
      throw DataError(file, 0, "duplicate data set name '" + s.name + "'");
  }
  write_atomically(path, overwrite, [&](const std::filesystem::path& temporary) {
    detail::write_hdf5_in_child(file, temporary, estimated_bytes(sets), [&](H5::H5File& f) {
      detail::write_string_attribute(f, "schema", std::string(dataset_schema));
      detail::write_int_attribute(f, "schema_version", dataset_schema_version);
      for (const DataSet& s : sets) write_group(f, s);
    });
  });
}

}  // namespace roughsphere::datasets
