#pragma once
// Solves a table of contacts read from a stream, writing one result line per input row in input
// order. Streaming: rows are read, solved (on `threads` threads) and written in chunks, so memory
// stays bounded whatever the table's length.
#include <cstddef>
#include <functional>
#include <istream>
#include <string>
#include <string_view>

#include "roughsphere/batch/batch_inputs.hpp"
#include "roughsphere/batch/batch_row.hpp"

namespace roughsphere::batch {

struct BatchSettings {
  RowInputs fixed;                       ///< values that apply to every row (the command line's flags)
  std::string default_model = "compact"; ///< when neither the row nor `fixed` names a model
  OutputFormat format = OutputFormat::csv;
  int threads = 0;                       ///< 0: one per hardware thread
  bool strict = false;                   ///< stop at the first bad row
  std::size_t chunk_rows = 16384;        ///< rows held in memory at once
};

struct BatchCounts {
  std::size_t rows = 0;          ///< data rows read (blank lines are skipped)
  std::size_t converged = 0;
  std::size_t model_failed = 0;  ///< not_converged or outside_validity
  std::size_t bad_input = 0;
  bool stopped = false;          ///< --strict stopped at a bad row
};

/// Reads the header and the rows from `in` and passes the output, in order, to `write` (in
/// pieces). `bad_row(line, message)` is called for each bad row, in order. Throws
/// std::invalid_argument for a missing or bad header (line 1); with `strict`, stops after the
/// first bad row (the rows before it are written, that row and the rest are not).
BatchCounts run_batch(std::istream& in, const BatchSettings& settings,
                      const std::function<void(std::string_view)>& write,
                      const std::function<void(std::size_t line, const std::string& message)>& bad_row);

}  // namespace roughsphere::batch
