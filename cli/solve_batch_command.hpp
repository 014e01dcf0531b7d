#pragma once
// `roughsphere solve --batch FILE|-`: a CSV table of contacts, one solve per row (the batch
// library, roughsphere/batch/run_batch.hpp, does the work; this parses the flags and prints).
// The flags of `solve` given beside --batch apply to every row.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "contact_options.hpp"
#include "full_model_options.hpp"

namespace roughsphere::cli {

struct SolveBatchOptions {
  std::optional<std::string> input;  ///< --batch FILE, or "-" for standard input
  std::optional<std::string> out;    ///< --out F.csv | F.jsonl (default: CSV on standard output)
  int threads = 0;
  bool strict = false;

  /// Adds --batch, --out, --threads and --strict to `solve`. With --batch, --sigma and --F are
  /// no longer required on the command line (the table gives them).
  void register_on(CLI::App& solve);
  bool requested() const { return input.has_value(); }

  /// Runs the batch. Exit codes: 0 every row converged; 3 some row's model did not converge or
  /// is outside its validity (its row says so) and no row was bad; 2 some row was bad (each
  /// named by line on standard error; the other rows are still solved and written, unless
  /// --strict, which stops at the first and, with --out, writes no file).
  int run(const CLI::App& solve, const ContactOptions& contact, const FullModelCliOptions& full,
          const std::string& model, bool json) const;
};

}  // namespace roughsphere::cli
