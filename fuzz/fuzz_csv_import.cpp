// libFuzzer harness: datasets::read_points_csv, for any file content, either returns a table that
// keeps every promise of csv_import.hpp (see point_table_checks.hpp: values finite and > 0 in SI,
// arrays of matching lengths) or throws DataError naming the file; it never crashes, hangs or
// lets another exception escape.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.hpp"
#include "point_table_checks.hpp"
#include "roughsphere/datasets/csv_import.hpp"
#include "roughsphere/datasets/data_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roughsphere;
  const auto path = fuzz::write_input("points.csv", data, size);
  try {
    fuzz::check_point_table(datasets::read_points_csv(path));
  } catch (const datasets::DataError& e) {
    fuzz::require(e.file() == path.string(), "a DataError names the CSV file");
    fuzz::require(!e.detail().empty(), "a DataError says what is wrong");
  }
  return 0;
}
