// libFuzzer harness: the HDF5 readers' public path, datasets::read_data_file and
// datasets::read_sweep_table with the DEFAULT ReadOptions (isolate = true: each file is first
// read in a forked child, so the HDF5 C library's own crashes and hangs on corrupt files become a
// DataError; see read_options.hpp), fed the same bytes. Property: each reader either returns
// content that passes its own validation (validation_errors empty: finite, physical values in SI)
// or throws DataError naming the file; never a crash, a hang, or another exception.
//
// A crash or sanitizer report inside the child is, by design, turned into a DataError (its stderr
// is silenced): child_sanitizer_reports.hpp collects such reports and fails the input unless the
// memory error lies in the HDF5 C library itself (not ours, and contained by design).
//
// HDF5 loops forever on many corrupt files; the library stops such a child after
// ReadOptions::timeout_seconds (60 s by default), so one such input costs 2 x 60 s. To explore
// faster, ROUGHSPHERE_FUZZ_HDF5_TIMEOUT=SECONDS (1..60) shortens only that bound; everything else
// stays the default public path. Unset (the replay tests, scripts/fuzz.sh by default): 60 s.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "child_sanitizer_reports.hpp"
#include "fuzz_input_file.hpp"
#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/dataset.hpp"
#include "roughsphere/datasets/read_options.hpp"
#include "roughsphere/datasets/store.hpp"
#include "roughsphere/datasets/sweep_table.hpp"

namespace {

roughsphere::datasets::ReadOptions read_options() {
  roughsphere::datasets::ReadOptions options;  // isolate = true
  if (const char* text = std::getenv("ROUGHSPHERE_FUZZ_HDF5_TIMEOUT")) {
    const long seconds = std::strtol(text, nullptr, 10);
    if (seconds >= 1 && seconds <= 60) options.timeout_seconds = static_cast<unsigned>(seconds);
  }
  return options;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roughsphere;
  using fuzz::require;
  static const datasets::ReadOptions options = read_options();
  fuzz::route_child_sanitizer_reports();
  const auto path = fuzz::write_input("input.h5", data, size);
  try {
    const datasets::DataFile f = datasets::read_data_file(path, options);
    require(f.path == path.string(), "a data file names its path");
    for (const datasets::DataSet& s : f.sets)
      require(datasets::validation_errors(s).empty(), "every set read is valid");
  } catch (const datasets::DataError& e) {
    require(e.file() == path.string(), "a DataError names the file");
    require(!e.detail().empty(), "a DataError says what is wrong");
  }
  fuzz::triage_child_sanitizer_reports();
  try {
    const datasets::SweepTable t = datasets::read_sweep_table(path, options);
    require(datasets::validation_errors(t).empty(), "a sweep table read is valid");
  } catch (const datasets::DataError& e) {
    require(e.file() == path.string(), "a DataError names the file");
    require(!e.detail().empty(), "a DataError says what is wrong");
  }
  fuzz::triage_child_sanitizer_reports();
  return 0;
}
