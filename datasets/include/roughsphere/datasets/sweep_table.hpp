#pragma once
// A generic table of named double columns with units plus one status string per row, with file
// attributes saying how it was made: the store for the full model's reference sweep (for
// refitting correlations). Independent of the model's types: plain column vectors.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "roughsphere/datasets/atomic_file.hpp"
#include "roughsphere/datasets/read_options.hpp"

namespace roughsphere::datasets {

/// Value of the root attribute `schema` in a sweep file, and the version this code writes.
inline constexpr std::string_view sweep_schema = "roughsphere-sweep";
inline constexpr int sweep_schema_version = 1;

struct SweepColumn {
  std::string name;   ///< e.g. "alpha", "P0_ratio", "load_N" (same character rules as set names)
  std::string units;  ///< "1" for dimensionless, else a unit the units library knows ("m", "Pa", "N")
  std::vector<double> values;
};

struct SweepTable {
  std::string generator;  ///< e.g. "roughsphere sweep"
  std::string version;    ///< generator version, e.g. "0.1.0"
  std::string grid;       ///< human description of the grid ("alpha 1e-3..1e2 x 40 log, tau ...")
  std::string notes;      ///< free text (optional)
  std::vector<SweepColumn> columns;  ///< kept in this order in the file
  std::vector<std::string> status;   ///< one per row: "converged", "not_converged", ...

  std::size_t rows() const noexcept { return status.size(); }
  /// Appends a column; throws DataError on a duplicate name or a length that does not match.
  void add_column(std::string name, std::string units, std::vector<double> values);
  /// The column with that name, or nullptr.
  const SweepColumn* find(std::string_view name) const;
  /// The column with that name; throws DataError naming the available columns otherwise.
  const SweepColumn& column(std::string_view name) const;
};

/// Every problem of a table: empty generator/version/grid, no columns, bad or duplicate column
/// names, unknown units, a column whose length differs from `status`, an empty status string, a
/// non-finite value in a row whose status is "converged" (other rows may hold NaN).
std::vector<std::string> validation_errors(const SweepTable& table);

/// Reads and validates a sweep file; throws DataError naming the file on any problem (a crash of
/// the HDF5 library on a corrupt file included: see read_options.hpp).
SweepTable read_sweep_table(const std::filesystem::path& path, const ReadOptions& options = {});

/// Validates, then writes atomically (temporary file + rename; no overwrite unless allowed).
void write_sweep_table(const std::filesystem::path& path, const SweepTable& table,
                       Overwrite overwrite);

}  // namespace roughsphere::datasets
