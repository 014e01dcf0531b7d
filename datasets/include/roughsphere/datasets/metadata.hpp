#pragma once
// The small TOML file that carries a data set's attributes at import (see datasets/README.md,
// "Importing"): name, title, source, synthetic, materials, E1, nu1, E2, nu2, rho, sigma, m are
// required; c1 and c2, H_mic, mu, digitized, notes and a [webplotdigitizer] table are optional.
// Quantities are strings with a unit ("207 GPa", "12.7 mm", "1.2 um") or bare SI numbers.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "roughsphere/datasets/csv_import.hpp"
#include "roughsphere/datasets/dataset.hpp"

namespace roughsphere::datasets {

/// The axes of a WebPlotDigitizer export: `x = "load [N]"`, `y = "contact_radius [mm]"`.
struct WebPlotDigitizerAxes {
  std::string x;
  std::string y;
  std::size_t line = 0;  ///< line of the [webplotdigitizer] table in the metadata file
};

struct ImportMetadata {
  DataSet set;             ///< attributes filled in; the point arrays are empty
  std::string file;        ///< the metadata file
  std::size_t name_line = 0;  ///< line of `name`, for errors about the name (duplicates)
  std::optional<WebPlotDigitizerAxes> webplotdigitizer;  ///< set: the CSV is a WPD export
};

/// Reads a metadata file. Throws DataError(file, line, ...) on TOML syntax errors, unknown keys,
/// wrong types, unknown units and values out of range; DataError(file, 0, ...) naming a missing
/// required key and what it expects.
ImportMetadata read_metadata_toml(const std::filesystem::path& path);

/// Combines metadata and the points of `csv` (a table CSV, or a WebPlotDigitizer export when the
/// metadata has a [webplotdigitizer] table) into a validated set.
DataSet import_data_set(const std::filesystem::path& csv, const ImportMetadata& metadata);

/// The metadata file that `read_metadata_toml` reads back to the same attributes: every number in
/// SI, printed in its shortest round-trip form.
std::string to_metadata_toml(const DataSet& set);

}  // namespace roughsphere::datasets
