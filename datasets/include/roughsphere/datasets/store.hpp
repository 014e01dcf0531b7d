#pragma once
// The data-set store: one HDF5 file per source, one group per data set. Layout (readable by
// h5dump and h5py without this code) in datasets/README.md.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "roughsphere/datasets/atomic_file.hpp"
#include "roughsphere/datasets/dataset.hpp"
#include "roughsphere/datasets/read_options.hpp"

namespace roughsphere::datasets {

/// Value of the root attribute `schema` in a data-set file.
inline constexpr std::string_view dataset_schema = "roughsphere-datasets";
/// Value of the root attribute `schema_version` this code writes and the newest it reads.
inline constexpr int dataset_schema_version = 1;

/// The content of one data-set file.
struct DataFile {
  std::string path;
  std::vector<DataSet> sets;  ///< in group-name order

  /// The set with that name, or nullptr.
  const DataSet* find(std::string_view name) const;
};

/// Reads and validates every set of a file (schema: root attributes, required group attributes,
/// no unknown attributes or members, known units converted to SI, `validation_errors` empty).
/// Throws DataError naming the file (and group) on a missing, corrupt, truncated or invalid file;
/// never crashes on a bad file (the HDF5 library's own crashes are contained in a child process,
/// see read_options.hpp).
DataFile read_data_file(const std::filesystem::path& path, const ReadOptions& options = {});

/// Validates every set (and that names are unique), then writes them atomically: a temporary file
/// renamed into place; an existing file is kept unless `overwrite` is Overwrite::allow. Values are
/// written in SI (`units` = "N" or "m"). The same sets give the same bytes.
void write_data_file(const std::filesystem::path& path, const std::vector<DataSet>& sets,
                     Overwrite overwrite);

}  // namespace roughsphere::datasets
