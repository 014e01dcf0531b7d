// libFuzzer harness: datasets::read_webplotdigitizer_csv. The input's first line holds the two axis
// labels separated by '|' ("load [N]|contact_radius [mm]"; without a '|' the whole line is the x
// label and y is "contact_radius [mm]"), as a metadata file would give them; the rest is the
// WebPlotDigitizer export. Property: either a table that keeps every promise of csv_import.hpp
// (point_table_checks.hpp), or a DataError naming the export (data problems) or the label file
// (label problems); never a crash, a hang or another exception.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input_file.hpp"
#include "point_table_checks.hpp"
#include "roughsphere/datasets/csv_import.hpp"
#include "roughsphere/datasets/data_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roughsphere;
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t nl = input.find('\n');
  const std::string labels = input.substr(0, nl);
  const std::string body = nl == std::string::npos ? std::string() : input.substr(nl + 1);
  const std::size_t bar = labels.find('|');
  const std::string x = labels.substr(0, bar);
  const std::string y = bar == std::string::npos ? "contact_radius [mm]" : labels.substr(bar + 1);

  const auto path = fuzz::write_input("wpd.csv", reinterpret_cast<const std::uint8_t*>(body.data()),
                                      body.size());
  const std::string label_file = "metadata.toml";
  try {
    fuzz::check_point_table(datasets::read_webplotdigitizer_csv(path, x, y, label_file, 7));
  } catch (const datasets::DataError& e) {
    fuzz::require(e.file() == path.string() || (e.file() == label_file && e.line() == 7),
                  "a DataError names the export, or the label file at the labels' line");
    fuzz::require(!e.detail().empty(), "a DataError says what is wrong");
  }
  return 0;
}
