#pragma once
// An error in a data file (HDF5 store, CSV, TOML metadata), tied to the file and, where there is
// one, the line it came from: "points.csv:7: load = -2 N must be > 0".
#include <cstddef>
#include <stdexcept>
#include <string>

namespace roughsphere::datasets {

class DataError : public std::runtime_error {
 public:
  /// `line` is 1-based; 0 means the problem has no line (a missing attribute, a corrupt file).
  DataError(std::string file, std::size_t line, const std::string& message);

  const std::string& file() const noexcept { return file_; }
  std::size_t line() const noexcept { return line_; }
  /// The message without the "file:line: " prefix.
  const std::string& detail() const noexcept { return detail_; }

 private:
  std::string file_;
  std::size_t line_;
  std::string detail_;
};

}  // namespace roughsphere::datasets
