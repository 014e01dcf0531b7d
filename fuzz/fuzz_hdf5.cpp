// libFuzzer harness: the HDF5 readers' public path, datasets::read_data_file and
// datasets::read_sweep_table with isolation on as by default (each file is first read in a forked
// child, so the HDF5 C library's own crashes and hangs on corrupt files become a DataError; see
// read_options.hpp), fed the same bytes. The child's deadline is 2 s instead of the default 60 s:
// the same code path, but an input on which HDF5 loops forever (frequent: a corrupt global heap)
// costs 2 s of fuzzing time, not a minute, so a bounded CI run stays bounded. Property: each reader either returns
// content that passes its own validation (validation_errors empty: finite, physical values in SI)
// or throws DataError naming the file; never a crash, a hang, or another exception.
//
// A crash or sanitizer report inside the child is, by design, turned into a DataError (its stderr
// is silenced): child_sanitizer_reports.hpp collects such reports and fails the input unless the
// memory error lies in the HDF5 C library itself (not ours, and contained by design).
#include <cstddef>
#include <cstdint>
#include <string>

#include "child_sanitizer_reports.hpp"
#include "fuzz_input_file.hpp"
#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/dataset.hpp"
#include "roughsphere/datasets/read_options.hpp"
#include "roughsphere/datasets/store.hpp"
#include "roughsphere/datasets/sweep_table.hpp"

namespace {
const roughsphere::datasets::ReadOptions kReadOptions{/*isolate=*/true, /*timeout_seconds=*/2};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roughsphere;
  using fuzz::require;
  fuzz::route_child_sanitizer_reports();
  const auto path = fuzz::write_input("input.h5", data, size);
  try {
    const datasets::DataFile f = datasets::read_data_file(path, kReadOptions);
    require(f.path == path.string(), "a data file names its path");
    for (const datasets::DataSet& s : f.sets)
      require(datasets::validation_errors(s).empty(), "every set read is valid");
  } catch (const datasets::DataError& e) {
    require(e.file() == path.string(), "a DataError names the file");
    require(!e.detail().empty(), "a DataError says what is wrong");
  }
  fuzz::triage_child_sanitizer_reports();
  try {
    const datasets::SweepTable t = datasets::read_sweep_table(path, kReadOptions);
    require(datasets::validation_errors(t).empty(), "a sweep table read is valid");
  } catch (const datasets::DataError& e) {
    require(e.file() == path.string(), "a DataError names the file");
    require(!e.detail().empty(), "a DataError says what is wrong");
  }
  fuzz::triage_child_sanitizer_reports();
  return 0;
}
